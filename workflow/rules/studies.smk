# Studies (data/studies/<name>.yaml) come later in this file.
