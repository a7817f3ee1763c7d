model: rocr6
path: {type: polyline, waypoints: [[350,350,300],[350,450,300],[250,450,300]], blend_radius: 10}
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]
