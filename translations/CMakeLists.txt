# translations: filled in by later issues
