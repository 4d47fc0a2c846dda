{case: shock_tube, left: {rho: 1, p: 1, v: 0}, right: {rho: 0.1, p: 0.1, v: 0}, x_min: -1, x_max: 1, mass: 0.01, t_end: 0.1, "description": 'flow style, "quoted"'}
