# Deliberately broken: the map image is truncated.
map: truncated_map.yaml
rooms: []
doors: []
