# tests for memo/
