"""Robot programs from the certified motion plan (docs/export.md): the neutral plan (export/plan.py) and its
pure translations to URScript, RAPID and KRL. Pure: no printing, no file I/O (the CLI writes the files)."""
