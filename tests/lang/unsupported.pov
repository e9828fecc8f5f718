isosurface { function { x * x + y * y - 1 } }
