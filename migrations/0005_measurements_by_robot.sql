-- ListMeasurements filters by the robot that relayed a measurement (issue 14), paged by id.
CREATE INDEX measurements_robot_idx ON measurements (robot_id, id) WHERE robot_id IS NOT NULL;
