// Placeholder so the module builds before its sources land; delete when the module has sources.
