label_0 = "closed"; time_0 = 1.070856; q_0 = 0.185
label_1 = "unloading"; time_1 = 1.281024; q_1 = 0.709
label_2 = "opening"; time_2 = 1.351080; q_2 = 21.456
label_3 = "just open"; time_3 = 1.391112; q_3 = 249.628
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 323.791
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 312.258
label_6 = "closing"; time_6 = 1.581264; q_6 = -38.745
label_7 = "just closed"; time_7 = 1.591272; q_7 = -195.585
panels = 8; wmax = 212.451; half_width = 2.25; z_lo = -4; z_hi = 5
