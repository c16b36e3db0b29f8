-- What each robot says it is (issue 20): a VDA 5050 vehicle's factsheet (section 6.15) as the
-- bridge forwards it on the RobotLink stream (Hello.factsheet, then RobotMessage.factsheet when
-- it changes). One row per robot that sent one, replaced whole; robots without one (Roomwise's
-- own agent) have no row. A table of its own, so the heartbeats that update every robot row
-- each second do not rewrite the lists. Shown on GET /v1/robots (docs/api.md).
CREATE TABLE robot_factsheets (
    robot_id           text PRIMARY KEY REFERENCES robots (id),
    protocol           text NOT NULL,
    protocol_version   text NOT NULL,
    manufacturer       text NOT NULL,
    serial_number      text NOT NULL,
    series_name        text NOT NULL,
    series_description text NOT NULL,
    agv_kinematic      text NOT NULL,
    agv_class          text NOT NULL,
    max_speed_mps      double precision
        CONSTRAINT robot_factsheets_speed_range CHECK (max_speed_mps >= 0),
    max_load_kg        double precision
        CONSTRAINT robot_factsheets_load_range CHECK (max_load_kg >= 0),
    localization_types text[] NOT NULL,
    navigation_types   text[] NOT NULL,
    supported_actions  text[] NOT NULL,
    received_at        timestamptz NOT NULL
);
