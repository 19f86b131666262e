label_0 = "closed"; time_0 = 1.080864; q_0 = 0.069
annulus_z_0 = -0.009865; prolapse_0 = -0.09334
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.294
annulus_z_1 = -0.009746; prolapse_1 = -0.09635
label_2 = "opening"; time_2 = 1.361088; q_2 = 33.560
annulus_z_2 = -0.009562; prolapse_2 = -0.10450
label_3 = "just open"; time_3 = 1.391112; q_3 = 316.170
annulus_z_3 = -0.009851; prolapse_3 = -0.10556
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 394.253
annulus_z_4 = -0.010458; prolapse_4 = -0.10376
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 370.950
annulus_z_5 = -0.011030; prolapse_5 = -0.09892
label_6 = "closing"; time_6 = 1.571256; q_6 = -18.520
annulus_z_6 = -0.011223; prolapse_6 = -0.09560
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -307.908
annulus_z_7 = -0.010833; prolapse_7 = -0.09111
panels = 8; wmax = 399.527; half_width = 2.25; z_lo = -4; z_hi = 5
