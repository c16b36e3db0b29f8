-- Cross-server freshness (issue 19): each committed change to what an allocation snapshot holds
-- (tasks: submissions, claims, results, cancels, requeues; a door's is_used; a charging station's
-- status or robot) sends a notification on the channel roomwise_changes whose payload is the
-- writing session's application_name. A server names its sessions, ignores its own
-- notifications (it counts its own writes already) and reloads its snapshot at once for another
-- server's. Lease renewals and odometry sums change nothing a decision reads: they notify not.
-- PostgreSQL sends notifications at commit and folds identical ones of one transaction.
CREATE FUNCTION roomwise_notify_change() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    PERFORM pg_notify('roomwise_changes', current_setting('application_name'));
    RETURN NULL;
END
$$;

CREATE TRIGGER tasks_notify_change
    AFTER INSERT OR DELETE OR UPDATE OF status, priority, dependency, earliest_start, attempts,
        robot_id, target_x_m, target_y_m, target_room_id
    ON tasks FOR EACH STATEMENT EXECUTE FUNCTION roomwise_notify_change();

CREATE TRIGGER doors_notify_use
    AFTER UPDATE OF is_used ON doors
    FOR EACH ROW WHEN (OLD.is_used IS DISTINCT FROM NEW.is_used)
    EXECUTE FUNCTION roomwise_notify_change();

CREATE TRIGGER stations_notify_change
    AFTER UPDATE ON charging_stations
    FOR EACH ROW WHEN (OLD.status IS DISTINCT FROM NEW.status
                       OR OLD.robot_id IS DISTINCT FROM NEW.robot_id)
    EXECUTE FUNCTION roomwise_notify_change();
