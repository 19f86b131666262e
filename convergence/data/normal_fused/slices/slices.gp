label_0 = "closed"; time_0 = 1.080864; q_0 = 0.079
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.313
label_2 = "opening"; time_2 = 1.361088; q_2 = 33.673
label_3 = "just open"; time_3 = 1.401120; q_3 = 355.716
label_4 = "peak flow"; time_4 = 1.441152; q_4 = 397.433
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 369.198
label_6 = "closing"; time_6 = 1.571256; q_6 = -23.532
label_7 = "just closed"; time_7 = 1.591272; q_7 = -257.959
panels = 8; wmax = 544.734; half_width = 2.25; z_lo = -4; z_hi = 5
