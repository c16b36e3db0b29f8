# A test schedule for the default office with fixed doors (tests/integration/vda5050): every
# office door always open, every other room's door always closed, so a task into a meeting room
# fails at its door and one into an office succeeds.
dwell_minutes: [3, 12]
default_profile: closed
profiles:
  closed:
    base: 0.0
    rules: []
  office:
    base: 1.0
    rules: []
