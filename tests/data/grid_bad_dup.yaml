# resolution twice
image: grid_tiny.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
occupied_thresh: 0.65
resolution: 0.2
free_thresh: 0.196
