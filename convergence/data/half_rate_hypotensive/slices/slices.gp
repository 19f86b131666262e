label_0 = "closed"; time_0 = 1.070856; q_0 = 0.185
annulus_z_0 = -0.010546; prolapse_0 = -0.09065
label_1 = "unloading"; time_1 = 1.281024; q_1 = 0.709
annulus_z_1 = -0.010508; prolapse_1 = -0.09183
label_2 = "opening"; time_2 = 1.351080; q_2 = 21.456
annulus_z_2 = -0.010674; prolapse_2 = -0.09383
label_3 = "just open"; time_3 = 1.391112; q_3 = 249.628
annulus_z_3 = -0.011247; prolapse_3 = -0.09467
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 323.791
annulus_z_4 = -0.011912; prolapse_4 = -0.09444
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 312.258
annulus_z_5 = -0.012300; prolapse_5 = -0.09433
label_6 = "closing"; time_6 = 1.581264; q_6 = -38.745
annulus_z_6 = -0.012141; prolapse_6 = -0.09235
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -195.585
annulus_z_7 = -0.011952; prolapse_7 = -0.09247
panels = 8; wmax = 212.451; half_width = 2.25; z_lo = -4; z_hi = 5
