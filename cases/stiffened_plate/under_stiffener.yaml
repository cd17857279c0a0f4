# The stiffened plate of case.yaml with the charge under a stiffener: the stiffeners on x = 0 and
# y = +-0.1 m (under_stiffener.msh from stiffened_plate.geo); the one on x = 0 lies on the
# quarter model's symmetry plane and is modelled as half of itself (stiffener_half, 2 mm: half
# the 4 mm bar), its nodes held in that plane by the symmetry of the mesh and of the load.
scene: plate_charge
end_time: 4e-4
output_interval: 2e-5
charge:
  mass: 0.05
  standoff: 0
water:
  box: 0,0.2,0,0.2,-0.15,0
  boundary: wall,open,wall,open,open,open
  pressure: 0
sph:
  dx: 0.006
  density: continuity
  sponge_width: 0.03
shell:
  mesh: cases/stiffened_plate/under_stiffener.msh
  part_plate_thickness: 0.003
  part_plate_material: steel
  part_stiffener_thickness: 0.004
  part_stiffener_material: steel
  part_stiffener_half_thickness: 0.002
  part_stiffener_half_material: steel
  bc_xmin: ux,ry,rz
  bc_ymin: uy,rx,rz
  bc_xmax: clamped
  bc_ymax: clamped
cpl:
  structure: fem
  wetted_parts: plate
