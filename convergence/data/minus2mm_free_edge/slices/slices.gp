label_0 = "closed"; time_0 = 1.080864; q_0 = 0.079
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.311
label_2 = "opening"; time_2 = 1.361088; q_2 = 33.302
label_3 = "just open"; time_3 = 1.391112; q_3 = 315.006
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 392.080
label_5 = "decelerating"; time_5 = 1.501200; q_5 = 367.324
label_6 = "closing"; time_6 = 1.571256; q_6 = -23.110
label_7 = "just closed"; time_7 = 1.591272; q_7 = 72.961
panels = 8; wmax = 277.379; half_width = 2.25; z_lo = -4; z_hi = 5
