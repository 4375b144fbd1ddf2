// Stands in for a pipeline stage that has no sources yet, so its library target still exists.
