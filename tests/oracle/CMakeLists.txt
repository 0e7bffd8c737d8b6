# tests for oracle/
