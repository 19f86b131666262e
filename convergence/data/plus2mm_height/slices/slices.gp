label_0 = "closed"; time_0 = 1.080864; q_0 = 0.089
annulus_z_0 = -0.009409; prolapse_0 = -0.09981
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.320
annulus_z_1 = -0.009204; prolapse_1 = -0.10370
label_2 = "opening"; time_2 = 1.361088; q_2 = 34.252
annulus_z_2 = -0.008924; prolapse_2 = -0.11524
label_3 = "just open"; time_3 = 1.391112; q_3 = 295.685
annulus_z_3 = -0.009190; prolapse_3 = -0.11504
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 402.727
annulus_z_4 = -0.010103; prolapse_4 = -0.11479
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 371.352
annulus_z_5 = -0.010936; prolapse_5 = -0.11444
label_6 = "closing"; time_6 = 1.571256; q_6 = -18.387
annulus_z_6 = -0.011222; prolapse_6 = -0.11350
label_7 = "just closed"; time_7 = 1.591272; q_7 = 8.906
annulus_z_7 = -0.011276; prolapse_7 = -0.10178
panels = 8; wmax = 386.642; half_width = 2.25; z_lo = -4; z_hi = 5
