-- What the robots reported driving for each task (docs/evaluation.md), summed over all of the
-- task's attempts, failed ones included: distance, battery used by thesis eq. 3.1 with the
-- robot's true weights (percent of a full battery) and simulated seconds spent moving. NULL while
-- no attempt has reported odometry (agents that do not measure it, tasks never attempted).
ALTER TABLE tasks
    ADD COLUMN distance_m    double precision CONSTRAINT tasks_distance_non_negative CHECK (distance_m >= 0),
    ADD COLUMN energy_pct    double precision CONSTRAINT tasks_energy_non_negative CHECK (energy_pct >= 0),
    ADD COLUMN drive_seconds double precision CONSTRAINT tasks_drive_non_negative CHECK (drive_seconds >= 0);
