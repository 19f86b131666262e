label_0 = "closed"; time_0 = 1.080864; q_0 = -8.899
label_1 = "unloading"; time_1 = 1.291032; q_1 = -13.035
label_2 = "opening"; time_2 = 1.361088; q_2 = 34.776
label_3 = "just open"; time_3 = 1.391112; q_3 = 248.219
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 311.971
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 297.419
label_6 = "closing"; time_6 = 1.581264; q_6 = -27.142
label_7 = "just closed"; time_7 = 1.591272; q_7 = -167.753
panels = 8; wmax = 285.688; half_width = 2.25; z_lo = -4; z_hi = 5
