label_0 = "closed"; time_0 = 0.289884; q_0 = 0.104
annulus_z_0 = -0.007226; prolapse_0 = -0.07666
label_1 = "unloading"; time_1 = 0.499800; q_1 = 0.292
annulus_z_1 = -0.007361; prolapse_1 = -0.08187
label_2 = "opening"; time_2 = 0.569772; q_2 = 24.161
annulus_z_2 = -0.007648; prolapse_2 = -0.10691
label_3 = "just open"; time_3 = 0.599760; q_3 = 309.770
annulus_z_3 = -0.007904; prolapse_3 = -0.10776
label_4 = "peak flow"; time_4 = 0.629748; q_4 = 350.939
annulus_z_4 = -0.008289; prolapse_4 = -0.10773
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 331.354
annulus_z_5 = -0.007985; prolapse_5 = -0.10720
label_6 = "closing"; time_6 = 0.759696; q_6 = 10.702
annulus_z_6 = -0.008369; prolapse_6 = -0.10382
label_7 = "just closed"; time_7 = 0.789684; q_7 = -3.666
annulus_z_7 = -0.008400; prolapse_7 = -0.09299
panels = 8; wmax = 294.339; half_width = 2.25; z_lo = -4; z_hi = 5
