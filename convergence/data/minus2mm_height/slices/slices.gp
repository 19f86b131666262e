label_0 = "closed"; time_0 = 1.080864; q_0 = -1.654
label_1 = "unloading"; time_1 = 1.291032; q_1 = -9.294
label_2 = "opening"; time_2 = 1.361088; q_2 = 27.063
label_3 = "just open"; time_3 = 1.391112; q_3 = 329.505
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 406.878
label_5 = "decelerating"; time_5 = 1.501200; q_5 = 378.728
label_6 = "closing"; time_6 = 1.571256; q_6 = -26.481
label_7 = "just closed"; time_7 = 1.591272; q_7 = -118.138
panels = 8; wmax = 535.051; half_width = 2.25; z_lo = -4; z_hi = 5
