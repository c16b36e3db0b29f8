# Deliberately broken: station 2 stands in a wall.
map: ../l_building/map.yaml
rooms:
  - {id: 1, name: Lab 1, kind: lab, x_min: 5.2, x_max: 9.4, y_min: 1.7, y_max: 6.0}
doors:
  - {id: 11, name: Door 1, x: 7.3, y: 0.9, room: 1}
charging_stations:
  - {id: 1, name: Station 1, x: -0.6, y: 0.4}
  - {id: 2, name: Station 2, x: 4.0, y: 4.0}
