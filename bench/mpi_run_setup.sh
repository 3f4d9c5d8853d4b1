# Sourced by bench/mpi_*.sh once they have read their own arguments, with
# $duration set and the --set arguments left in "$@": OpenMPI's
# run-as-root variables (and oversubscription, for more ranks than cores),
# a work folder removed on exit, and sets=(...), the overrides of each run.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sets=(--set time.duration="$duration" --set "analysis.window=[0.0,$duration]" "$@")
