# One regression test (cmake -P): render SCENE at the reference settings, compare it with
# REFERENCE, keep the render, the diff and the figures in OUT_DIR, and when any scene in OUT_DIR
# failed, (re)write OUT_DIR/report.html with thumbnails and figures for every scene.
# Variables: LANCER, SCENE, REFERENCE, OUT_DIR, NAME, RENDER_ARGS, COMPARE_ARGS, OIIOTOOL (optional).
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY ${OUT_DIR})
set(result ${OUT_DIR}/${NAME}.json)
if(NOT EXISTS ${REFERENCE})
  file(WRITE ${result} "{\"test\": \"${NAME}\", \"passed\": false, \"violations\": [\"no reference ${REFERENCE}\"]}")
  message(FATAL_ERROR "${NAME}: no reference ${REFERENCE}; run scripts/update-references")
endif()
separate_arguments(render_args UNIX_COMMAND "${RENDER_ARGS}")
separate_arguments(compare_args UNIX_COMMAND "${COMPARE_ARGS}")
execute_process(
  COMMAND ${LANCER} render ${SCENE} ${render_args} -o ${OUT_DIR}/${NAME}.exr -o ${OUT_DIR}/${NAME}.png
          --compare ${REFERENCE} ${compare_args} --diff ${OUT_DIR}/${NAME}-diff.png --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE figures ERROR_VARIABLE log)
if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
  file(WRITE ${result} "{\"test\": \"${NAME}\", \"passed\": false, \"violations\": [\"lancer exited with ${rc}\"]}")
  message(FATAL_ERROR "${NAME}: lancer failed (exit ${rc}):\n${log}")
endif()
file(WRITE ${result} "${figures}")
if(OIIOTOOL AND NOT EXISTS ${OUT_DIR}/${NAME}-reference.png)
  execute_process(COMMAND ${OIIOTOOL} ${REFERENCE} --ch R,G,B --colorconvert linear sRGB -d uint8 -o ${OUT_DIR}/${NAME}-reference.png
                  OUTPUT_QUIET ERROR_QUIET)
endif()

# the report page, written whenever some scene in OUT_DIR has failed
file(LOCK ${OUT_DIR}/.report.lock GUARD PROCESS TIMEOUT 60)
file(GLOB results ${OUT_DIR}/*.json)
set(any_failed FALSE)
set(rows "")
foreach(r IN LISTS results)
  file(READ ${r} text)
  get_filename_component(scene ${r} NAME_WE)
  string(JSON passed ERROR_VARIABLE jerr GET "${text}" passed)
  if(jerr)
    set(passed OFF)
  endif()
  if(NOT passed)
    set(any_failed TRUE)
    set(status "<b style='color:#c00'>FAIL</b>")
  else()
    set(status "<b style='color:#080'>pass</b>")
  endif()
  set(fig "")
  foreach(key mae rmse relmse max_error over_percent nonfinite_test)
    string(JSON v ERROR_VARIABLE jerr GET "${text}" overall ${key})
    if(NOT jerr)
      string(APPEND fig "${key} ${v}<br>")
    endif()
  endforeach()
  string(JSON nv ERROR_VARIABLE jerr LENGTH "${text}" violations)
  if(NOT jerr AND nv GREATER 0)
    math(EXPR last "${nv} - 1")
    foreach(i RANGE ${last})
      string(JSON v GET "${text}" violations ${i})
      string(APPEND fig "<span style='color:#c00'>${v}</span><br>")
    endforeach()
  endif()
  string(APPEND rows "<tr><td>${scene}<br>${status}</td>"
         "<td><img src='${scene}.png' width=192></td><td><img src='${scene}-reference.png' width=192></td>"
         "<td><img src='${scene}-diff.png' width=192></td><td style='font-family:monospace'>${fig}</td></tr>\n")
endforeach()
if(any_failed)
  file(WRITE ${OUT_DIR}/report.html
       "<html><head><title>lancer regression report</title></head><body><h1>lancer regression report</h1>\n"
       "<p>Rendered, reference, and false-colour error (black 0, red = fail threshold, white = 2x).</p>\n"
       "<table border=1 cellpadding=4><tr><th>scene</th><th>rendered</th><th>reference</th><th>diff</th><th>figures</th></tr>\n"
       "${rows}</table></body></html>\n")
endif()
file(LOCK ${OUT_DIR}/.report.lock RELEASE)

if(rc EQUAL 1)
  message(FATAL_ERROR "${NAME}: render differs from ${REFERENCE}\n${figures}\n"
          "rendered: ${OUT_DIR}/${NAME}.exr (and .png)\ndiff:     ${OUT_DIR}/${NAME}-diff.png\n"
          "report:   ${OUT_DIR}/report.html")
endif()
message(STATUS "${NAME}: matches ${REFERENCE}")
