label_0 = "closed"; time_0 = 1.080864; q_0 = -25.703
label_1 = "unloading"; time_1 = 1.291032; q_1 = -45.832
label_2 = "opening"; time_2 = 1.361088; q_2 = 37.846
label_3 = "just open"; time_3 = 1.401120; q_3 = 213.318
label_4 = "peak flow"; time_4 = 1.441152; q_4 = 239.786
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 229.965
label_6 = "closing"; time_6 = 1.581264; q_6 = -41.138
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -163.935
panels = 8; wmax = 370.499; half_width = 2.25; z_lo = -4; z_hi = 5
