label_0 = "closed"; time_0 = 0.159936; q_0 = 0.180
label_1 = "unloading"; time_1 = 0.229908; q_1 = 0.059
label_2 = "opening"; time_2 = 0.259896; q_2 = 0.159
label_3 = "just open"; time_3 = 0.289884; q_3 = 0.127
label_4 = "peak flow"; time_4 = 0.319872; q_4 = 0.212
label_5 = "decelerating"; time_5 = 0.369852; q_5 = 0.087
label_6 = "closing"; time_6 = 0.429828; q_6 = 0.179
label_7 = "just closed"; time_7 = 0.429828; q_7 = 0.179
panels = 8; wmax = 14.674; half_width = 2.25; z_lo = -4; z_hi = 5
