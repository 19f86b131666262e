label_0 = "closed"; time_0 = 0.280224; q_0 = 0.366
label_1 = "unloading"; time_1 = 0.480384; q_1 = 0.974
label_2 = "opening"; time_2 = 0.550440; q_2 = 12.379
label_3 = "just open"; time_3 = 0.630504; q_3 = 222.060
label_4 = "peak flow"; time_4 = 0.710568; q_4 = 237.832
label_5 = "decelerating"; time_5 = 0.740592; q_5 = 213.577
label_6 = "closing"; time_6 = 0.780624; q_6 = -106.805
label_7 = "just closed"; time_7 = 0.790632; q_7 = -213.425
panels = 8; wmax = 215.033; half_width = 2.25; z_lo = -4; z_hi = 5
