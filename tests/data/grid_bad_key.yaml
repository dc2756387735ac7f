# an unknown key
image: grid_tiny.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
colour: red
occupied_thresh: 0.65
free_thresh: 0.196
