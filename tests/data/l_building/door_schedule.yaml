# Ground-truth door occupancy of the L building (format: docs/simulator.md), for the evaluation
# on a second building (docs/evaluation.md). Written independently of the office's schedule:
# each room kind follows its own rhythm, so what the cost model must learn differs per door.
# Times are UTC hours of the simulated clock; days ISO weekdays, "weekdays", "weekend", "all".

dwell_minutes: [4, 15]

# The lab (and any other kind without a profile): people come late and stay late.
default_profile: lab

profiles:
  lab:
    base: 0.05
    rules:
      - {days: weekdays, hours: [10, 19], p: 0.7}
      - {days: weekdays, hours: [12, 13], p: 0.2}   # the lab empties at lunch

  # Office 2: an early team, away for a long lunch, gone by mid-afternoon on Fridays.
  office:
    base: 0.03
    rules:
      - {days: weekdays, hours: [7, 12], p: 0.9}
      - {days: weekdays, hours: [12, 14], p: 0.3}
      - {days: weekdays, hours: [14, 17], p: 0.8}
      - {days: [5], hours: [14, 17], p: 0.2}

  # Meeting 3: open between meetings, closed while one runs (morning block, early afternoon).
  meeting:
    base: 0.1
    rules:
      - {days: weekdays, hours: [8, 18], p: 0.65}
      - {days: weekdays, hours: [9, 11], p: 0.05}
      - {days: weekdays, hours: [14, 15], p: 0.05}

  # Storage 4: opened for the morning delivery and the evening restock only.
  storage:
    base: 0.02
    rules:
      - {days: weekdays, hours: [7, 9], p: 0.85}
      - {days: weekdays, hours: [16, 17], p: 0.75}
