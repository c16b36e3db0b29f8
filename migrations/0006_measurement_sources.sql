-- Imported history (POST /v1/measurements:import, docs/api.md): a measurement from a source other
-- than a robot (an access-control or door-contact log) keeps the source's name and its own id
-- there, so importing the same file twice stores each reading once.
ALTER TABLE measurements ADD COLUMN source text;
ALTER TABLE measurements ADD COLUMN source_id text;
CREATE UNIQUE INDEX measurements_source_idx ON measurements (source, source_id)
    WHERE source IS NOT NULL;
