label_0 = "closed"; time_0 = 1.080864; q_0 = -1.654
annulus_z_0 = -0.010022; prolapse_0 = -0.08290
label_1 = "unloading"; time_1 = 1.291032; q_1 = -9.294
annulus_z_1 = -0.009746; prolapse_1 = -0.08408
label_2 = "opening"; time_2 = 1.361088; q_2 = 27.063
annulus_z_2 = -0.009894; prolapse_2 = -0.08696
label_3 = "just open"; time_3 = 1.391112; q_3 = 329.505
annulus_z_3 = -0.010511; prolapse_3 = -0.08834
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 406.878
annulus_z_4 = -0.011427; prolapse_4 = -0.08787
label_5 = "decelerating"; time_5 = 1.501200; q_5 = 378.728
annulus_z_5 = -0.011914; prolapse_5 = -0.08568
label_6 = "closing"; time_6 = 1.571256; q_6 = -26.481
annulus_z_6 = -0.012189; prolapse_6 = -0.08465
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -118.138
annulus_z_7 = -0.010057; prolapse_7 = -0.08224
panels = 8; wmax = 535.051; half_width = 2.25; z_lo = -4; z_hi = 5
