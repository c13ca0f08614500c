# Writes ${CMAKE_BINARY_DIR}/generated/git_revision.cc at every build, touching it only when the
# revision changes, so `wrft version` never reports a stale commit and unchanged builds stay cached.
set(WRFT_GIT_REVISION_CC ${CMAKE_BINARY_DIR}/generated/git_revision.cc)
add_custom_target(wrft_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${WRFT_GIT_REVISION_CC}
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitRevision.cmake
  BYPRODUCTS ${WRFT_GIT_REVISION_CC}
  COMMENT "" VERBATIM)
# Also once at configure time, so the file exists for the generator.
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                -DOUTPUT=${WRFT_GIT_REVISION_CC} -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitRevision.cmake)
