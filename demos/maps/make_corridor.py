#!/usr/bin/env python3
"""Writes corridor.pgm / corridor.yaml: the office corridor of thesis Figure 6.9c as a ROS
map_server map (0.05 m cells, 8 m x 5 m). A corridor 3 m wide along x between two rows of
offices with doors; unknown space (never seen by the laser) right of the building. The two
curtains of the navigation scenes hang across the corridor at x = 4 m and are not part of the
map (it holds the static world only)."""
RES, W, H = 0.05, 160, 100
FREE, OCC, UNKNOWN = 254, 0, 205
grid = [[OCC] * W for _ in range(H)]  # grid[iy][ix], iy = 0 at the bottom


def fill(x0, y0, x1, y1, v):
    for iy in range(H):
        for ix in range(W):
            x, y = (ix + 0.5) * RES, (iy + 0.5) * RES
            if x0 <= x <= x1 and y0 <= y <= y1:
                grid[iy][ix] = v


fill(7.9, 0, 8.0, 5.0, UNKNOWN)
fill(0.1, 1.1, 7.8, 4.1, FREE)  # the corridor
for x0, x1 in ((0.1, 2.5), (2.6, 5.3), (5.4, 7.8)):
    fill(x0, 0.1, x1, 1.0, FREE)  # offices below
    fill(x0, 4.2, x1, 4.9, FREE)  # offices above
    # 0.8 m doors, none of them near the curtains' line x = 4
    fill(x0 + 0.3, 1.0, x0 + 1.1, 1.1, FREE)
    fill(x1 - 1.1, 4.1, x1 - 0.3, 4.2, FREE)

with open("corridor.pgm", "wb") as f:
    f.write(b"P5\n# thesis Figure 6.9c corridor, demos/maps/make_corridor.py\n%d %d\n255\n" % (W, H))
    for iy in reversed(range(H)):  # the first image row is the top of the map
        f.write(bytes(grid[iy]))
with open("corridor.yaml", "w") as f:
    f.write("image: corridor.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
