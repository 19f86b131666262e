label_0 = "closed"; time_0 = 1.879248; q_0 = 0.065
annulus_z_0 = -0.010048; prolapse_0 = -0.07497
label_1 = "unloading"; time_1 = 2.089164; q_1 = 0.197
annulus_z_1 = -0.010027; prolapse_1 = -0.07834
label_2 = "opening"; time_2 = 2.159136; q_2 = 34.831
annulus_z_2 = -0.010808; prolapse_2 = -0.09294
label_3 = "just open"; time_3 = 2.189124; q_3 = 405.177
annulus_z_3 = -0.010794; prolapse_3 = -0.09515
label_4 = "peak flow"; time_4 = 2.219112; q_4 = 499.809
annulus_z_4 = -0.011149; prolapse_4 = -0.09487
label_5 = "decelerating"; time_5 = 2.289084; q_5 = 445.024
annulus_z_5 = -0.011138; prolapse_5 = -0.09477
label_6 = "closing"; time_6 = 2.369052; q_6 = -111.793
annulus_z_6 = -0.011722; prolapse_6 = -0.09289
label_7 = "end of beat"; time_7 = 2.399040; q_7 = -33.539
annulus_z_7 = -0.010764; prolapse_7 = -0.08415
panels = 8; wmax = 464.325; half_width = 2.25; z_lo = -4; z_hi = 5
