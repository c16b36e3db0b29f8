# Deliberately broken: the map is a directory (an empty path names the building's own folder).
map: "."
rooms:
  - {id: 1, name: Lab 1, kind: lab, x_min: 5.2, x_max: 9.4, y_min: 1.7, y_max: 6.0}
  - {id: 2, name: Office 2, kind: office, x_min: 9.6, x_max: 13.7, y_min: 1.7, y_max: 6.0}
doors:
  - {id: 11, name: Door 1, x: 7.3, y: 0.9, room: 1}
  - {id: 12, name: Door 2, x: 11.65, y: 0.9, room: 2}
