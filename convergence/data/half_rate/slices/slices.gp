label_0 = "closed"; time_0 = 1.080864; q_0 = 0.152
annulus_z_0 = -0.010476; prolapse_0 = -0.07743
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.448
annulus_z_1 = -0.010596; prolapse_1 = -0.08081
label_2 = "opening"; time_2 = 1.361088; q_2 = 39.084
annulus_z_2 = -0.010918; prolapse_2 = -0.09090
label_3 = "just open"; time_3 = 1.391112; q_3 = 317.472
annulus_z_3 = -0.011282; prolapse_3 = -0.09409
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 398.104
annulus_z_4 = -0.011698; prolapse_4 = -0.09412
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 375.372
annulus_z_5 = -0.011889; prolapse_5 = -0.09501
label_6 = "closing"; time_6 = 1.571256; q_6 = -27.167
annulus_z_6 = -0.011805; prolapse_6 = -0.09389
label_7 = "end of beat"; time_7 = 1.591272; q_7 = 59.323
annulus_z_7 = -0.011212; prolapse_7 = -0.07500
panels = 8; wmax = 247.902; half_width = 2.25; z_lo = -4; z_hi = 5
