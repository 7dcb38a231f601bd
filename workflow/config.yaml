# Defaults of the spdeshape cohort workflow; override with --configfile or --config KEY=VALUE.
manifest: cohort.tsv
output: results
spdeshape: spdeshape
subject_options: ""
# Subjects with meshes of their own (FreeSurfer subjects, `cohort manifest`) need a template
# for per-vertex features: add e.g. "--template /path/to/SUBJECTS_DIR/fsaverage".
classify_options: "--features thickness,siwks --landmarks 0,100,200 --groups AD,CU"
# Cores of a subject job (its --cpus-per-task; the pipeline uses 2 well).
subject_threads: 2
# Memory (MB) and time (minutes) of a subject job; 0 takes them from `spdeshape cohort
# resources`, the estimate from each subject's surfaces and subject_options.
subject_mem_mb: 0
subject_runtime: 0
# Memory (MB) and time (minutes) of the cohort job (the summary and the classification).
cohort_mem_mb: 16000
cohort_runtime: 120
