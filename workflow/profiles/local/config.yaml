# Local runs (the default): all cores of this machine, every subject attempted even if
# some fail, interrupted jobs rerun.
cores: all
keep-going: true
rerun-incomplete: true
printshellcmds: true
