# Makes the fuzz targets' seed corpora from the demo study, one folder per
# target under OUT:
#   cmake -DCLI=<intentscope-cli> -DMANIFEST_FUZZER=<fuzz_manifest>
#         -DSCENE=<resources/scenes/pick-place-12.json> -DOUT=<dir> -P make_seeds.cmake
# The CLI simulates the one-participant demo study and trains models on it;
# the CSV seeds are its streams cut to a few rows (a fuzzer mutates small
# inputs much faster, and a longer file adds no new code path).
foreach(_var CLI MANIFEST_FUZZER SCENE OUT)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "make_seeds.cmake: -D${_var}=... is required")
  endif()
endforeach()

# Made in a sibling folder that then replaces OUT, so that a fuzzer starting
# meanwhile, or a build killed half-way, never sees a half-made corpus.
set(_final "${OUT}")
set(OUT "${_final}.new")
set(_work "${_final}.work")
file(REMOVE_RECURSE "${OUT}" "${_work}")
foreach(_dir csv manifest scene labels model hmm)
  file(MAKE_DIRECTORY "${OUT}/${_dir}")
endforeach()
file(MAKE_DIRECTORY "${_work}")

function(_run)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "XDG_CACHE_HOME=${_work}/cache" ${ARGN}
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "make_seeds.cmake: `${ARGN}` failed (${_rc}):\n${_out}")
  endif()
endfunction()

set(_study "${_work}/study")
_run("${CLI}" simulate --participants 1 --trials-per-block 1 --threads 1 --out "${_study}")
# aoi+gs, the smallest feature set, for both models: a likelihood-ratio
# model of all eight features is 38 KB, read by the same code, and was
# fuzzed at a quarter of the speed.
_run("${CLI}" train "${_study}" --no-cache --threads 1 --features aoi+gs --out "${_work}/model.json")
_run("${CLI}" train "${_study}" --no-cache --threads 1 --scoring likelihood --features aoi+gs
     --out "${_work}/model-likelihood.json")

# CSV: the first rows of each stream of one trial.
file(GLOB _trial LIST_DIRECTORIES true "${_study}/trials/*")
list(SORT _trial)
list(GET _trial 0 _trial)
foreach(_stream gaze head hands objects)
  file(STRINGS "${_trial}/${_stream}.csv" _lines LIMIT_COUNT 6)
  list(JOIN _lines "\n" _text)
  file(WRITE "${OUT}/csv/${_stream}.csv" "${_text}\n")
endforeach()

# Manifest: the tiny study's, written by the target itself so that its
# stream checks match the files it loads, and the demo's own (whose checks
# name other files: the mismatch path).
_run("${CMAKE_COMMAND}" -E env "INTENTSCOPE_FUZZ_MANIFEST_SEED=${OUT}/manifest/tiny-study.json"
     "${MANIFEST_FUZZER}" -runs=0)
file(COPY_FILE "${_study}/study.json" "${OUT}/manifest/demo-study.json")

file(COPY_FILE "${SCENE}" "${OUT}/scene/pick-place-12.json")
file(COPY_FILE "${_study}/labels.csv" "${OUT}/labels/labels.csv")
file(COPY_FILE "${_work}/model.json" "${OUT}/model/likelihood-ratio.json")
file(COPY_FILE "${_work}/model-likelihood.json" "${OUT}/model/likelihood.json")

# HMM: the model's pick HMM; sequences of its state means; and both in one
# object, which the target scores.
file(READ "${_work}/model-likelihood.json" _model)
string(JSON _hmm GET "${_model}" pick)
file(WRITE "${OUT}/hmm/model.json" "${_hmm}\n")
string(JSON _mean0 GET "${_hmm}" means 0)
string(JSON _mean1 GET "${_hmm}" means 1)
set(_sequences "[[${_mean0}, ${_mean1}, ${_mean0}], [${_mean1}]]")
file(WRITE "${OUT}/hmm/sequences.json" "{\"sequences\": ${_sequences}}\n")
string(JSON _both SET "${_hmm}" sequences "${_sequences}")
file(WRITE "${OUT}/hmm/model-and-sequences.json" "${_both}\n")

file(REMOVE_RECURSE "${_work}")
file(TOUCH "${OUT}/.stamp")
file(REMOVE_RECURSE "${_final}")
file(RENAME "${OUT}" "${_final}")
