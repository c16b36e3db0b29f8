# Deliberately broken: resolution is negative.
map: negative_resolution_map.yaml
rooms: []
doors: []
