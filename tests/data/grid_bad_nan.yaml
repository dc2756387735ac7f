# resolution is not a number
image: grid_tiny.pgm
resolution: nan
origin: [0.0, 0.0, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
