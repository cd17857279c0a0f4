# Contact explosion under a stiffened plate: 50 g of TNT (a sphere, radius 19.5 mm) touching the
# middle of the central panel of a clamped 0.4 m x 0.4 m mild-steel plate, 3 mm thick, with
# 40 mm x 4 mm flat-bar stiffeners on its dry side on x = +-0.1 m and y = +-0.1 m (the mesh
# mid_panel.msh from stiffened_plate.geo), in water, void-backed. Quarter model: the water box's
# x = 0 and y = 0 sides are symmetry planes through the charge's axis, its other sides open with
# an absorbing layer. Only the plate is wetted (-cpl_wetted_parts plate); the stiffeners are dry.
# under_stiffener.yaml moves the charge under a stiffener; run.py runs both and the bare plate.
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
  mesh: cases/stiffened_plate/mid_panel.msh
  part_plate_thickness: 0.003
  part_plate_material: steel
  part_stiffener_thickness: 0.004
  part_stiffener_material: steel
  # symmetry on x = 0 and y = 0 (the normal displacement and the rotations that would tilt a
  # cell across the plane), clamped on the outer edges
  bc_xmin: ux,ry,rz
  bc_ymin: uy,rx,rz
  bc_xmax: clamped
  bc_ymax: clamped
cpl:
  structure: fem
  wetted_parts: plate
