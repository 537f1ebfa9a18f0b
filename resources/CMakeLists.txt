# resources: filled in by later issues
