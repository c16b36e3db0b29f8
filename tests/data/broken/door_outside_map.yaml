# Deliberately broken: door 12 is outside the map.
map: ../l_building/map.yaml
rooms:
  - {id: 1, name: Lab 1, kind: lab, x_min: 5.2, x_max: 9.4, y_min: 1.7, y_max: 6.0}
  - {id: 2, name: Office 2, kind: office, x_min: 9.6, x_max: 13.7, y_min: 1.7, y_max: 6.0}
doors:
  - {id: 12, name: Door 2, x: 14.3, y: 4.0, room: 2}
