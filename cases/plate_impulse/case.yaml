# Elastoplastic impulse: a clamped 0.5 m x 0.5 m mild-steel plate, 5 mm thick, given a uniform
# initial velocity of 50 m/s (an idealised impulsive blast load). The permanent centre deflection
# is compared with Jones' rigid-plastic estimate in README.md.
scene: shell
end_time: 0.004
shell:
  plate_size: 0.5,0.5
  plate_cells: 24,24
  part_plate_thickness: 0.005
  part_plate_material: steel
  nip: 5
  initial_velocity: 0,0,50
  bc_edge_xmin: clamped
  bc_edge_xmax: clamped
  bc_edge_ymin: clamped
  bc_edge_ymax: clamped
