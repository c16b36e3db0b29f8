# Ground-truth door occupancy of the default office (format: docs/simulator.md).
# Times are UTC hours of the simulated clock; days are ISO weekdays (Mon = 1 .. Sun = 7),
# or "weekdays", "weekend", "all". A profile's rules are applied in order (later ones win)
# over its base probability; hours: [from, to) in whole hours.

# A door keeps a sampled state for a uniform random time in [min, max] simulated minutes.
dwell_minutes: [3, 12]

# Used for room kinds without a profile of their own (another building's kinds).
default_profile: default

profiles:
  default:
    base: 0.1
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.5}

  office:
    base: 0.05
    rules:
      - {days: weekdays, hours: [7, 9], p: 0.3}
      - {days: weekdays, hours: [9, 12], p: 0.85}
      - {days: weekdays, hours: [12, 13], p: 0.5}
      - {days: weekdays, hours: [13, 17], p: 0.85}
      - {days: weekdays, hours: [17, 20], p: 0.2}
      - {days: weekend, hours: [10, 16], p: 0.1}

  meeting:
    base: 0.05
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.2}
      - {days: weekdays, hours: [10, 11], p: 0.9}
      - {days: weekdays, hours: [14, 16], p: 0.9}

  kitchen:
    base: 0.1
    rules:
      - {days: weekdays, hours: [7, 18], p: 0.4}
      - {days: weekdays, hours: [8, 9], p: 0.7}
      - {days: weekdays, hours: [12, 13], p: 0.95}
      - {days: weekdays, hours: [15, 16], p: 0.6}

  storage:
    base: 0.02
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.1}

  printer:
    base: 0.05
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.6}

# Per-door overrides: a named profile or an own {base, rules}.
doors:
  # Meeting 14 hosts the Monday and Thursday stand-ups: open in the morning block only.
  - door: 14
    base: 0.05
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.2}
      - {days: [1, 4], hours: [9, 10], p: 0.95}
  # Office 8 is a lab, mostly used in the afternoon.
  - door: 8
    base: 0.05
    rules:
      - {days: weekdays, hours: [9, 13], p: 0.3}
      - {days: weekdays, hours: [13, 19], p: 0.9}
