# Defaults of the spdeshape cohort workflow; override with --configfile or --config KEY=VALUE.
manifest: cohort.tsv
output: results
spdeshape: spdeshape
subject_options: ""
# Subjects with meshes of their own (FreeSurfer subjects, `cohort manifest`) need a template
# for per-vertex features: add e.g. "--template /path/to/SUBJECTS_DIR/fsaverage".
classify_options: "--features thickness,siwks --landmarks 0,100,200 --groups AD,CU"
subject_threads: 2
subject_mem_mb: 6000
subject_runtime: 60
