# Deliberately broken: x_min is not a number.
map: ../l_building/map.yaml
rooms:
  - {id: 1, name: Lab 1, kind: lab, x_min: wide, x_max: 9.4, y_min: 1.7, y_max: 6.0}
doors: []
