O_T_M_des: {translation: [0, 0, 0.15], rotation_xyzw: [0, 0, 0, 1]}
compensator: {mode: paper}
