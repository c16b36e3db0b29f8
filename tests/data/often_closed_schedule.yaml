# A test schedule for the default office where the ground truth makes rooms often closed:
# offices are nearly always open, every other room nearly always closed, all day, every day.
# With more work than robots, knowing this (the oracle) must not do worse than ignoring it
# (blind): the oracle goes to open rooms first.
dwell_minutes: [3, 12]
default_profile: closed
profiles:
  closed:
    base: 0.02
    rules: []
  office:
    base: 0.98
    rules: []
