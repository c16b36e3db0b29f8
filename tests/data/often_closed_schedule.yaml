# A test schedule for the default office where the ground truth makes rooms often closed:
# offices are nearly always open, every other room nearly always closed, all day, every day.
# Knowing this (the oracle) must not do worse than ignoring it (blind).
dwell_minutes: [3, 12]
default_profile: closed
profiles:
  closed:
    base: 0.1
    rules: []
  office:
    base: 0.9
    rules: []
