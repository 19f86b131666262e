label_0 = "closed"; time_0 = 1.080864; q_0 = -8.899
annulus_z_0 = -0.011971; prolapse_0 = -0.07424
label_1 = "unloading"; time_1 = 1.291032; q_1 = -13.035
annulus_z_1 = -0.011854; prolapse_1 = -0.07610
label_2 = "opening"; time_2 = 1.361088; q_2 = 34.776
annulus_z_2 = -0.011914; prolapse_2 = -0.07926
label_3 = "just open"; time_3 = 1.391112; q_3 = 248.219
annulus_z_3 = -0.012252; prolapse_3 = -0.07883
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 311.971
annulus_z_4 = -0.012853; prolapse_4 = -0.07597
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 297.419
annulus_z_5 = -0.013349; prolapse_5 = -0.07565
label_6 = "closing"; time_6 = 1.581264; q_6 = -27.142
annulus_z_6 = -0.013146; prolapse_6 = -0.07513
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -167.753
annulus_z_7 = -0.012912; prolapse_7 = -0.07528
panels = 8; wmax = 285.688; half_width = 2.25; z_lo = -4; z_hi = 5
