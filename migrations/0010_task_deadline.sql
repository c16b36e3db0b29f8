-- Deadlines of execute tasks (issue 18): when the user wants the task done by. NULL: none. The
-- expected dispatch policy tries a task at risk of missing it even at a low success probability;
-- a task finished after it, or still not done when it passes, counts as a deadline miss
-- (docs/api.md, docs/evaluation.md). Only execute tasks carry one.
ALTER TABLE tasks
    ADD COLUMN deadline timestamptz,
    ADD CONSTRAINT tasks_deadline_execute_only CHECK (deadline IS NULL OR type = 'Execute');
