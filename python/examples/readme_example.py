import os, subprocess, sys, tents  # README's ten lines: Gmsh mesh -> tents -> certificate -> VTU
geo = sys.argv[1] if len(sys.argv) > 1 else "meshes/geo/square_with_holes.geo"
os.makedirs("demo-out", exist_ok=True)
subprocess.run(["gmsh", "-2", geo, "-o", "demo-out/square.msh", "-v", "0"], check=True)
mesh = tents.read_space_mesh("demo-out/square.msh")  # Gmsh 2.2/4.1, read exactly
slab = tents.pitch(mesh, until=0.5, slope=1.0)  # auto: the box rule on a non-acute mesh
report = tents.certify(slab)  # exact: volumes, causality, k, levels, coverage of [0, 0.5]
print(f"{slab.GetNTents()} tents, k = {report['k']}, {report['levels']} levels, volume "
      f"{report['total_volume']['exact']}:", "CERTIFIED" if report["certified"] else "NOT CERTIFIED")
slab.write("demo-out/slab.vtu")  # open in ParaView: color by "tent" or "level"
