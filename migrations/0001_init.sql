-- Roomwise schema, after thesis Figure 4.2 (database ER diagram), tables 3.2-3.4 and section 4.2.
-- Forward-only: never edit this file once applied; add 0002_*.sql instead.
-- Run by the Migrator inside one transaction; no BEGIN/COMMIT here.
-- Units: positions in metres (map frame), battery in percent 0..100, durations in seconds,
-- every timestamp timestamptz (UTC). Weekday/slot in open_possibilities are UTC too.

-- Rooms: the thesis's "room range", an axis-aligned rectangle, limits inclusive.
CREATE TABLE rooms (
    id       integer PRIMARY KEY,
    name     text NOT NULL,
    kind     text NOT NULL DEFAULT '',
    x_min_m  double precision NOT NULL,
    x_max_m  double precision NOT NULL,
    y_min_m  double precision NOT NULL,
    y_max_m  double precision NOT NULL,
    CONSTRAINT rooms_limits_ordered CHECK (x_min_m <= x_max_m AND y_min_m <= y_max_m)
);

-- Doors between the corridor and a room. status = last measured "open"; NULL: never measured.
-- is_used: a robot holds a gather task for this door (thesis 4.2).
CREATE TABLE doors (
    id                    integer PRIMARY KEY,
    name                  text NOT NULL,
    x_m                   double precision NOT NULL,
    y_m                   double precision NOT NULL,
    room_id               integer NOT NULL REFERENCES rooms (id),
    init_open_possibility double precision NOT NULL DEFAULT 0.5
        CONSTRAINT doors_init_possibility_range CHECK (init_open_possibility BETWEEN 0 AND 1),
    status                boolean,
    last_update           timestamptz,
    is_used               boolean NOT NULL DEFAULT false
);
CREATE INDEX doors_room_idx ON doors (room_id);

-- Positions: a point and the room it lies in (NULL room = corridor).
CREATE TABLE positions (
    id      bigserial PRIMARY KEY,
    x_m     double precision NOT NULL,
    y_m     double precision NOT NULL,
    room_id integer REFERENCES rooms (id)
);

-- Custom points: the targets of execute tasks; the id is the task's target_id.
CREATE TABLE custom_points (
    id          bigserial PRIMARY KEY,
    position_id bigint NOT NULL UNIQUE REFERENCES positions (id),
    name        text NOT NULL DEFAULT ''
);

-- Robots as last seen by the server (thesis table 4.2 request message).
CREATE TABLE robots (
    id               text PRIMARY KEY CONSTRAINT robots_id_not_empty CHECK (id <> ''),
    last_battery_pct double precision
        CONSTRAINT robots_battery_range CHECK (last_battery_pct BETWEEN 0 AND 100),
    x_m              double precision,
    y_m              double precision,
    yaw_rad          double precision,
    connected        boolean NOT NULL DEFAULT false,
    last_seen        timestamptz
);

-- Charging stations and their state machine (thesis Figure 4.8). robot_id is the robot that
-- reserved it or charges on it; a free station has none.
CREATE TABLE charging_stations (
    id                integer PRIMARY KEY,
    name              text NOT NULL,
    x_m               double precision NOT NULL,
    y_m               double precision NOT NULL,
    status            text NOT NULL DEFAULT 'Free'
        CONSTRAINT charging_stations_status_valid
        CHECK (status IN ('Free', 'Charging', 'ChargingFinished', 'Reserved')),
    robot_id          text,
    battery_level_pct double precision NOT NULL DEFAULT 0
        CONSTRAINT charging_stations_battery_range CHECK (battery_level_pct BETWEEN 0 AND 100),
    remaining_s       double precision NOT NULL DEFAULT 0
        CONSTRAINT charging_stations_remaining_nonneg CHECK (remaining_s >= 0),
    updated_at        timestamptz,
    CONSTRAINT charging_stations_robot_iff_busy CHECK ((status = 'Free') = (robot_id IS NULL))
);

-- Tasks, thesis table 3.2 plus reliability columns. The target is one of custom_points (Execute),
-- doors (GatherEnvironmentInfo) or charging_stations (Charging); target_id is derived from it.
-- target_x_m/target_y_m/target_room_id copy the target's coordinates for the allocator.
CREATE SEQUENCE task_attempt_tokens;

CREATE TABLE tasks (
    id               bigserial PRIMARY KEY,
    type             text NOT NULL
        CONSTRAINT tasks_type_valid CHECK (type IN ('GatherEnvironmentInfo', 'Execute', 'Charging')),
    status           text NOT NULL DEFAULT 'Pending'
        CONSTRAINT tasks_status_valid
        CHECK (status IN ('Pending', 'Running', 'RanToCompletion', 'Canceled', 'Error')),
    priority         integer NOT NULL,
    custom_point_id  bigint REFERENCES custom_points (id),
    door_id          integer REFERENCES doors (id),
    station_id       integer REFERENCES charging_stations (id),
    target_id        bigint GENERATED ALWAYS AS (COALESCE(custom_point_id, door_id, station_id)) STORED,
    target_x_m       double precision NOT NULL,
    target_y_m       double precision NOT NULL,
    target_room_id   integer REFERENCES rooms (id),
    robot_id         text,
    dependency       bigint REFERENCES tasks (id),
    description      text NOT NULL DEFAULT '',
    attempts         integer NOT NULL DEFAULT 0 CONSTRAINT tasks_attempts_nonneg CHECK (attempts >= 0),
    last_error       text NOT NULL DEFAULT '',
    created_at       timestamptz NOT NULL,
    updated_at       timestamptz NOT NULL,
    earliest_start   timestamptz,
    start_time       timestamptz,
    finish_time      timestamptz,
    attempt_token    bigint NOT NULL DEFAULT 0,
    lease_expires_at timestamptz,
    -- Thesis table 3.1: gather 1, execute 2..4 (user-chosen), charging 5.
    CONSTRAINT tasks_priority_by_type CHECK (
        (type <> 'Execute' OR priority BETWEEN 2 AND 4)
        AND (type <> 'GatherEnvironmentInfo' OR priority = 1)
        AND (type <> 'Charging' OR priority = 5)),
    CONSTRAINT tasks_target_matches_type CHECK (
        ((type = 'Execute') = (custom_point_id IS NOT NULL))
        AND ((type = 'GatherEnvironmentInfo') = (door_id IS NOT NULL))
        AND ((type = 'Charging') = (station_id IS NOT NULL))),
    -- Only execute tasks depend on (execute) tasks, never on themselves.
    CONSTRAINT tasks_dependency_execute_only CHECK (dependency IS NULL OR type = 'Execute'),
    CONSTRAINT tasks_no_self_dependency CHECK (dependency <> id),
    CONSTRAINT tasks_running_has_robot CHECK (status <> 'Running' OR robot_id IS NOT NULL),
    CONSTRAINT tasks_finished_has_time CHECK (
        status NOT IN ('RanToCompletion', 'Error') OR finish_time IS NOT NULL)
);
-- The allocator's queries: unfinished work by type.
CREATE INDEX tasks_open_idx ON tasks (type, status) WHERE status IN ('Pending', 'Running');
-- Keyset pagination of ListTasks.
CREATE INDEX tasks_created_idx ON tasks (created_at, id);
-- A robot's running tasks (lease renewal, cancel notifications).
CREATE INDEX tasks_robot_running_idx ON tasks (robot_id) WHERE status = 'Running';
-- Lease expiry sweep.
CREATE INDEX tasks_lease_idx ON tasks (lease_expires_at) WHERE status = 'Running';
CREATE INDEX tasks_dependency_idx ON tasks (dependency) WHERE dependency IS NOT NULL;

-- Measurement results (thesis tables 3.3 and 4.1): a door seen open or closed.
CREATE TABLE measurements (
    id          bigserial PRIMARY KEY,
    door_id     integer NOT NULL REFERENCES doors (id),
    robot_id    text,
    measured_at timestamptz NOT NULL,
    open        boolean NOT NULL,
    received_at timestamptz NOT NULL
);
CREATE INDEX measurements_door_time_idx ON measurements (door_id, measured_at);

-- Door open possibility per ISO weekday (Monday = 1) and UTC time slot [slot_start, slot_end)
-- (thesis table 3.4). possibility = (k * init_possibility + opened) / (k + total), see
-- server/domain/open_possibility_learning.hpp.
CREATE TABLE open_possibilities (
    door_id          integer NOT NULL REFERENCES doors (id) ON DELETE CASCADE,
    weekday          smallint NOT NULL CONSTRAINT open_possibilities_weekday_iso CHECK (weekday BETWEEN 1 AND 7),
    slot_start       time NOT NULL,
    slot_end         time NOT NULL,
    init_possibility double precision NOT NULL
        CONSTRAINT open_possibilities_init_range CHECK (init_possibility BETWEEN 0 AND 1),
    possibility      double precision NOT NULL
        CONSTRAINT open_possibilities_possibility_range CHECK (possibility BETWEEN 0 AND 1),
    opened           bigint NOT NULL DEFAULT 0,
    total            bigint NOT NULL DEFAULT 0,
    PRIMARY KEY (door_id, weekday, slot_start),
    CONSTRAINT open_possibilities_slot_ordered CHECK (slot_end > slot_start),
    CONSTRAINT open_possibilities_counts CHECK (opened >= 0 AND total >= opened)
);

-- Cost model weights (thesis eqs. 3.2-3.4 and 4.3.1 thresholds): one current row each (id = 1).
-- Missing rows mean the defaults of server/domain/weights.hpp.
CREATE TABLE exe_weights (
    id          smallint PRIMARY KEY DEFAULT 1 CONSTRAINT exe_weights_single_row CHECK (id = 1),
    battery     double precision NOT NULL,
    waiting     double precision NOT NULL,
    possibility double precision NOT NULL,
    priority    double precision NOT NULL,
    threshold   double precision NOT NULL,
    updated_at  timestamptz NOT NULL
);
CREATE TABLE door_weights (
    id          smallint PRIMARY KEY DEFAULT 1 CONSTRAINT door_weights_single_row CHECK (id = 1),
    battery     double precision NOT NULL,
    time        double precision NOT NULL,
    possibility double precision NOT NULL,
    is_used     double precision NOT NULL,
    updated_at  timestamptz NOT NULL
);
CREATE TABLE charging_station_weights (
    id         smallint PRIMARY KEY DEFAULT 1
        CONSTRAINT charging_station_weights_single_row CHECK (id = 1),
    battery    double precision NOT NULL,
    time       double precision NOT NULL,
    updated_at timestamptz NOT NULL
);
CREATE TABLE thresholds (
    id                   smallint PRIMARY KEY DEFAULT 1 CONSTRAINT thresholds_single_row CHECK (id = 1),
    charging_battery_pct double precision NOT NULL
        CONSTRAINT thresholds_charging_range CHECK (charging_battery_pct BETWEEN 0 AND 100),
    reserve_battery_pct  double precision NOT NULL
        CONSTRAINT thresholds_reserve_range CHECK (reserve_battery_pct BETWEEN 0 AND 100),
    charge_target_pct    double precision NOT NULL
        CONSTRAINT thresholds_target_range CHECK (charge_target_pct BETWEEN 0 AND 100),
    gather_enabled       boolean NOT NULL,
    updated_at           timestamptz NOT NULL
);

-- Experiment results ("exe_rs" in Figure 4.2): one row per simulation run.
CREATE TABLE exe_rs (
    id          bigserial PRIMARY KEY,
    strategy    text NOT NULL,
    started_at  timestamptz NOT NULL,
    finished_at timestamptz,
    weights     jsonb NOT NULL DEFAULT '{}'::jsonb,
    metrics     jsonb NOT NULL DEFAULT '{}'::jsonb,
    notes       text NOT NULL DEFAULT '',
    CONSTRAINT exe_rs_time_ordered CHECK (finished_at IS NULL OR finished_at >= started_at)
);
