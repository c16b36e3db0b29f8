-- The --sim-epoch a simulated clock was started with (NULL: none, the default epoch), so a
-- restart with the same flag continues the clock instead of turning it back (issue 14;
-- docs/decisions.md, "Simulated time").
ALTER TABLE sim_clock ADD COLUMN requested_epoch timestamptz;
