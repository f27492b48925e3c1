"""Task files and behavior trees: located YAML (source), validation (spec, ports, schema), the
leaves, the py_trees builder (build) and what leaves share during a run (context)."""
