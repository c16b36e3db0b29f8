# Deliberately broken: room 1 has no kind.
map: ../l_building/map.yaml
rooms:
  - {id: 1, name: Lab 1, x_min: 5.2, x_max: 9.4, y_min: 1.7, y_max: 6.0}
doors: []
