# plugins: filled in by later issues
