# Deliberately broken: two rooms with id 1.
map: ../l_building/map.yaml
rooms:
  - {id: 1, name: Lab 1, kind: lab, x_min: 5.2, x_max: 9.4, y_min: 1.7, y_max: 6.0}
  - {id: 1, name: Office 2, kind: office, x_min: 9.6, x_max: 13.7, y_min: 1.7, y_max: 6.0}
doors: []
