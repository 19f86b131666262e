label_0 = "closed"; time_0 = 0.009996; q_0 = -114.422
annulus_z_0 = -0.009507; prolapse_0 = -0.10328
label_1 = "unloading"; time_1 = 0.019992; q_1 = 196.484
annulus_z_1 = -0.009280; prolapse_1 = -0.09472
label_2 = "opening"; time_2 = 0.029988; q_2 = -51.515
annulus_z_2 = -0.009501; prolapse_2 = -0.09789
label_3 = "just open"; time_3 = 0.039984; q_3 = -4.487
annulus_z_3 = -0.009765; prolapse_3 = -0.08845
label_4 = "peak flow"; time_4 = 0.049980; q_4 = 13.421
annulus_z_4 = -0.009703; prolapse_4 = -0.09308
label_5 = "decelerating"; time_5 = 0.059976; q_5 = -9.748
annulus_z_5 = -0.009785; prolapse_5 = -0.09245
label_6 = "closing"; time_6 = 0.069972; q_6 = 4.137
annulus_z_6 = -0.009819; prolapse_6 = -0.09246
label_7 = "just closed"; time_7 = 0.079968; q_7 = -1.502
annulus_z_7 = -0.009781; prolapse_7 = -0.09249
panels = 8; wmax = 559.263; half_width = 2.25; z_lo = -4; z_hi = 5
