label_0 = "closed"; time_0 = 1.089564; q_0 = 0.046
annulus_z_0 = -0.009187; prolapse_0 = -0.08442
label_1 = "unloading"; time_1 = 1.299480; q_1 = 0.346
annulus_z_1 = -0.009248; prolapse_1 = -0.08749
label_2 = "opening"; time_2 = 1.369452; q_2 = 85.102
annulus_z_2 = -0.009389; prolapse_2 = -0.10528
label_3 = "just open"; time_3 = 1.389444; q_3 = 365.270
annulus_z_3 = -0.009110; prolapse_3 = -0.10680
label_4 = "peak flow"; time_4 = 1.419432; q_4 = 459.900
annulus_z_4 = -0.009605; prolapse_4 = -0.10511
label_5 = "decelerating"; time_5 = 1.489404; q_5 = 414.941
annulus_z_5 = -0.009991; prolapse_5 = -0.10433
label_6 = "closing"; time_6 = 1.569372; q_6 = -132.160
annulus_z_6 = -0.009985; prolapse_6 = -0.10289
label_7 = "just closed"; time_7 = 1.599360; q_7 = -10.376
annulus_z_7 = -0.009496; prolapse_7 = -0.09301
panels = 8; wmax = 303.395; half_width = 2.25; z_lo = -4; z_hi = 5
