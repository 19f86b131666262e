label_0 = "closed"; time_0 = 1.080864; q_0 = 0.069
annulus_z_0 = -0.009675; prolapse_0 = -0.09310
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.299
annulus_z_1 = -0.009494; prolapse_1 = -0.09532
label_2 = "opening"; time_2 = 1.361088; q_2 = 31.896
annulus_z_2 = -0.009411; prolapse_2 = -0.10146
label_3 = "just open"; time_3 = 1.391112; q_3 = 313.327
annulus_z_3 = -0.010166; prolapse_3 = -0.10282
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 398.477
annulus_z_4 = -0.010706; prolapse_4 = -0.10219
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 373.179
annulus_z_5 = -0.011390; prolapse_5 = -0.09895
label_6 = "closing"; time_6 = 1.571256; q_6 = -23.475
annulus_z_6 = -0.011381; prolapse_6 = -0.09721
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -61.551
annulus_z_7 = -0.009537; prolapse_7 = -0.08893
panels = 8; wmax = 538.982; half_width = 2.25; z_lo = -4; z_hi = 5
