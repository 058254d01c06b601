# Cluster tests: `ambient cluster` against a real one-node Slurm cluster that each test starts
# and stops itself (scripts/slurm-local); labelled `cluster`, skipped (77) when not root.
set(ambient_cluster_dir ${CMAKE_CURRENT_LIST_DIR})
function(ambient_cluster_test name script)
  add_test(NAME cluster_${name}
           COMMAND bash ${ambient_cluster_dir}/${script} $<TARGET_FILE:ambient> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cluster_out/${name})
  # one Slurm cluster at a time on this machine: the tests share its CPUs
  set_tests_properties(cluster_${name} PROPERTIES LABELS cluster TIMEOUT 600 SKIP_RETURN_CODE 77
                       RESOURCE_LOCK slurm)
endfunction()

ambient_cluster_test(render cluster_render.sh)
ambient_cluster_test(sweep cluster_sweep.sh)
