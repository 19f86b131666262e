label_0 = "closed"; time_0 = 1.079568; q_0 = 0.033
label_1 = "unloading"; time_1 = 1.289484; q_1 = 0.206
label_2 = "opening"; time_2 = 1.359456; q_2 = 22.177
label_3 = "just open"; time_3 = 1.389444; q_3 = 285.302
label_4 = "peak flow"; time_4 = 1.429428; q_4 = 395.065
label_5 = "decelerating"; time_5 = 1.499400; q_5 = 368.875
label_6 = "closing"; time_6 = 1.569372; q_6 = 13.277
label_7 = "just closed"; time_7 = 1.599360; q_7 = -40.269
panels = 8; wmax = 276.34; half_width = 2.25; z_lo = -4; z_hi = 5
