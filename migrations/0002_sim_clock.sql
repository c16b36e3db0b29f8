-- The simulated clock (docs/decisions.md): time = epoch + speed * (wall - wall_anchor). Kept so
-- that a restarted server in simulation mode continues the same simulated time instead of
-- starting the day again (agents that kept running hold the same clock).
CREATE TABLE sim_clock (
    id           integer PRIMARY KEY CHECK (id = 1),
    epoch        timestamptz NOT NULL,
    wall_anchor  timestamptz NOT NULL,
    speed        double precision NOT NULL CHECK (speed > 0),
    updated_at   timestamptz NOT NULL DEFAULT now()
);
