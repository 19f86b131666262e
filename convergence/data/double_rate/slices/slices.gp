label_0 = "closed"; time_0 = 1.079568; q_0 = 0.033
annulus_z_0 = -0.009072; prolapse_0 = -0.10122
label_1 = "unloading"; time_1 = 1.289484; q_1 = 0.206
annulus_z_1 = -0.008830; prolapse_1 = -0.10271
label_2 = "opening"; time_2 = 1.359456; q_2 = 22.177
annulus_z_2 = -0.008466; prolapse_2 = -0.10571
label_3 = "just open"; time_3 = 1.389444; q_3 = 285.302
annulus_z_3 = -0.008986; prolapse_3 = -0.10492
label_4 = "peak flow"; time_4 = 1.429428; q_4 = 395.065
annulus_z_4 = -0.010152; prolapse_4 = -0.10484
label_5 = "decelerating"; time_5 = 1.499400; q_5 = 368.875
annulus_z_5 = -0.010806; prolapse_5 = -0.10199
label_6 = "closing"; time_6 = 1.569372; q_6 = 13.277
annulus_z_6 = -0.010942; prolapse_6 = -0.10102
label_7 = "end of beat"; time_7 = 1.599360; q_7 = -40.269
annulus_z_7 = -0.010725; prolapse_7 = -0.09937
panels = 8; wmax = 276.34; half_width = 2.25; z_lo = -4; z_hi = 5
