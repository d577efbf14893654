"""The peer of `skyleaf score` (bench/peer_compare.sh): what a user would write with trimesh + embreex.
One centroid ray per (triangle, light), lifted 1e-6 x the bounding radius toward the light.
  python peer_trimesh.py CANOPY.ply lights.csv   ->  prints total flux (W) and rays"""
import sys, numpy as np, trimesh
mesh = trimesh.load(sys.argv[1], process=False)
lights = np.genfromtxt(sys.argv[2], delimiter=",", skip_header=2, usecols=(2, 3, 4, 5))
n, area, c = mesh.face_normals, mesh.area_faces, mesh.triangles_center
lift = 1e-6 * np.linalg.norm(mesh.bounds[1] - mesh.bounds[0]) / 2
total, rays = 0.0, 0
for dx, dy, dz, e in lights:
    d = np.array([dx, dy, dz]); cos = n @ d; k = cos != 0
    o = c[k] + (np.sign(cos[k]) * lift)[:, None] * n[k]
    hit = mesh.ray.intersects_any(o, np.tile(d, (len(o), 1)))
    total += e * np.sum(np.abs(cos[k]) * area[k] * ~hit); rays += len(o)
print(f"total_flux_w {float(total)!r} rays {rays}")
