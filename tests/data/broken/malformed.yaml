# Deliberately broken: YAML syntax error.
map: ../l_building/map.yaml
rooms: [ {id: 1, name: x
