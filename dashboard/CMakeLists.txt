# dashboard: see its module README; filled in by its issue.
