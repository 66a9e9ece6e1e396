# The slides of the assignment (Russian and English, one beamer source) and their figures, which the
# project renders itself: nothing here is drawn by hand.
#   figures        renders every figure into figures/ of this build folder (no TeX needed)
#   slides         the figures, then slides-ru.pdf and slides-en.pdf with latexmk and LuaLaTeX
# Neither is part of the default build: `cmake --build --preset default --target slides`, or the test
# suite (the test slides_build builds them). Without TeX the slides are skipped, with a message here
# and a skipped test.

set(figures ${CMAKE_CURRENT_BINARY_DIR}/figures)
set(mutants ${PROJECT_SOURCE_DIR}/tests/submissions/mutants.json)
set(apply_mutant ${CMAKE_CURRENT_SOURCE_DIR}/apply_mutant.cmake)

# The reference with one mutant of the grader's corpus applied to its stages.cpp: the figures of a
# mistake show exactly the mistake the grader diagnoses.
function(mutant_program name mutant)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/mutants/${mutant}/stages.cpp)
  add_custom_command(OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DMUTANTS=${mutants} -DMUTANT=${mutant}
            -DINPUT=${PROJECT_SOURCE_DIR}/reference/stages.cpp -DOUTPUT=${source} -P ${apply_mutant}
    DEPENDS ${mutants} ${apply_mutant} ${PROJECT_SOURCE_DIR}/reference/stages.cpp
    COMMENT "Reference stages with mutant ${mutant}")
  add_library(${name}_stages OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name}_stages PUBLIC skinning_gl)
  skinning_program(${name} ${name}_stages "reference/skinning.vert")
  set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
endfunction()
mutant_program(figure_no_easing no_easing)          # stage 5 left out
mutant_program(figure_lerp lerp_not_normalised)     # stage 4: quaternions mixed without normalising

# The stage-3 mistake is in the shader: the reference's shader with the mutant, given with --shader.
set(normals_shader ${CMAKE_CURRENT_BINARY_DIR}/mutants/translation_on_normals/skinning.vert)
add_custom_command(OUTPUT ${normals_shader}
  COMMAND ${CMAKE_COMMAND} -DMUTANTS=${mutants} -DMUTANT=translation_on_normals
          -DINPUT=${PROJECT_SOURCE_DIR}/reference/skinning.vert -DOUTPUT=${normals_shader} -P ${apply_mutant}
  DEPENDS ${mutants} ${apply_mutant} ${PROJECT_SOURCE_DIR}/reference/skinning.vert
  COMMENT "Reference shader with mutant translation_on_normals")

# What every render reads besides its program.
file(GLOB model_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/human/*.bin)
set(render_inputs ${model_files} ${PROJECT_SOURCE_DIR}/reference/skinning.vert
  ${PROJECT_SOURCE_DIR}/shaders/shading.frag ${PROJECT_SOURCE_DIR}/shaders/lines.vert
  ${PROJECT_SOURCE_DIR}/shaders/lines.frag)

# One figure folder: PROGRAM (a target) run with ARGS, writing FILES (names in the folder).
function(figure folder)
  cmake_parse_arguments(ARG "" "PROGRAM" "ARGS;FILES;DEPENDS" ${ARGN})
  set(outputs "")
  foreach(file ${ARG_FILES})
    list(APPEND outputs ${figures}/${folder}/${file})
  endforeach()
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${figures}/${folder}
    COMMAND $<TARGET_FILE:${ARG_PROGRAM}> ${ARG_ARGS} > ${figures}/${folder}.txt
    DEPENDS ${ARG_PROGRAM} ${render_inputs} ${ARG_DEPENDS}
    COMMENT "Figure ${folder}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY slide_figure_files ${outputs})
endfunction()

set(pose_files pose_0.png pose_1.png pose_2.png pose_3.png pose_4.png pose_5.png)
# The transition from poses[0] to poses[1] (the chest turns 120 degrees), at six equal time steps.
set(strip_times 0,0.2,0.4,0.6,0.8,1)
set(strip_files t_0.000.png t_0.200.png t_0.400.png t_0.600.png t_0.800.png t_1.000.png)

figure(poses PROGRAM skinning_reference FILES ${pose_files}
  ARGS --render-poses --size 240x480 --out ${figures}/poses)
figure(eased PROGRAM skinning_reference FILES ${strip_files}
  ARGS --render ${strip_times} --size 240x480 --out ${figures}/eased)
figure(linear PROGRAM figure_no_easing FILES ${strip_files}
  ARGS --render ${strip_times} --size 240x480 --out ${figures}/linear)
figure(slerp PROGRAM skinning_reference FILES t_0.500.png
  ARGS --render 0.5 --skeleton --size 360x540 --out ${figures}/slerp)
figure(lerp PROGRAM figure_lerp FILES t_0.500.png
  ARGS --render 0.5 --skeleton --size 360x540 --out ${figures}/lerp)
figure(normals_right PROGRAM skinning_reference FILES t_1.000.png
  ARGS --render 1 --size 480x960 --out ${figures}/normals_right)
figure(normals_wrong PROGRAM skinning_reference FILES t_1.000.png DEPENDS ${normals_shader}
  ARGS --render 1 --size 480x960 --shader ${normals_shader} --out ${figures}/normals_wrong)
figure(rest PROGRAM slide_figures FILES rest_pose.png
  ARGS rest-pose ${figures}/rest/rest_pose.png 400x560)
# Stage 6: a tube twisted at its joint, linear blend and dual quaternions side by side.
figure(candy_wrapper PROGRAM slide_figures FILES candy_wrapper.png
  DEPENDS ${PROJECT_SOURCE_DIR}/reference/skinning_dq.vert
  ARGS candy-wrapper ${figures}/candy_wrapper/candy_wrapper.png 960x320)
figure(ease PROGRAM slide_figures FILES ease.dat
  ARGS ease ${figures}/ease/ease.dat)

# "Reading the report": the grader's real output on a submission with two known mistakes, the
# translation applied to normals (stage 3) and nlerp without the shortest path (stage 4).
set(example ${CMAKE_CURRENT_BINARY_DIR}/report_example)
add_custom_command(OUTPUT ${example}/stages.cpp ${example}/skinning.vert
  COMMAND ${CMAKE_COMMAND} -DMUTANTS=${mutants} -DMUTANT=nlerp
          -DINPUT=${PROJECT_SOURCE_DIR}/reference/stages.cpp -DOUTPUT=${example}/stages.cpp -P ${apply_mutant}
  COMMAND ${CMAKE_COMMAND} -DMUTANTS=${mutants} -DMUTANT=translation_on_normals
          -DINPUT=${PROJECT_SOURCE_DIR}/reference/skinning.vert -DOUTPUT=${example}/skinning.vert
          -P ${apply_mutant}
  DEPENDS ${mutants} ${apply_mutant} ${PROJECT_SOURCE_DIR}/reference/stages.cpp
          ${PROJECT_SOURCE_DIR}/reference/skinning.vert
  COMMENT "Example submission for the report frames")
set(report_images student_t_5.500.png reference_t_5.500.png diff_t_5.500.png)
list(TRANSFORM report_images PREPEND ${figures}/report/images/)
add_custom_command(OUTPUT ${figures}/report_console.txt ${report_images}
  COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DSUBMISSION=${example} -DOUT=report
          -DCONSOLE=report_console.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/grade_example.cmake
  WORKING_DIRECTORY ${figures}
  DEPENDS grade ${example}/stages.cpp ${example}/skinning.vert ${render_inputs}
          ${CMAKE_CURRENT_SOURCE_DIR}/grade_example.cmake ${PROJECT_SOURCE_DIR}/grader/config/default.json
  COMMENT "Figure report (grading the example submission)")
set_property(GLOBAL APPEND PROPERTY slide_figure_files ${figures}/report_console.txt ${report_images})

get_property(figure_files GLOBAL PROPERTY slide_figure_files)
add_custom_target(figures DEPENDS ${figure_files})

# The PDFs: latexmk with LuaLaTeX (fontspec, DejaVu fonts with Cyrillic), run in the build folder so
# that figures/ is found; the source folder is on TEXINPUTS. One job per language.
find_program(LATEXMK latexmk)
find_program(LUALATEX lualatex)
set(languages ru en)
if(NOT LATEXMK OR NOT LUALATEX)
  message(STATUS "Slides skipped: latexmk or lualatex not found (scripts/install-deps.sh --slides "
    "installs them); the figures can still be made: --target figures")
  set(slides_found FALSE)
else()
  set(slides_found TRUE)
  # One LaTeX run at a time: each takes a core, and the first run on a machine builds LuaTeX's font
  # cache, which two runs at once would both write.
  set_property(GLOBAL APPEND PROPERTY JOB_POOLS latex=1)
  set(pdfs "")
  foreach(language ${languages})
    set(job slides-${language})
    file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${job}.tex
      CONTENT "\\def\\slideslang{${language}}\\input{slides.tex}\n")
    add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${job}.pdf
      COMMAND ${CMAKE_COMMAND} -E env TEXINPUTS=${CMAKE_CURRENT_SOURCE_DIR}//:
              ${LATEXMK} -lualatex -interaction=nonstopmode -halt-on-error -file-line-error -silent
              ${job}.tex
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slides.tex ${CMAKE_CURRENT_BINARY_DIR}/${job}.tex ${figure_files}
      COMMENT "Slides ${job}.pdf"
      JOB_POOL latex
      VERBATIM)
    list(APPEND pdfs ${CMAKE_CURRENT_BINARY_DIR}/${job}.pdf)
  endforeach()
  add_custom_target(slides DEPENDS ${pdfs})
endif()

# Tests, in the plain build only (SKINNING_BUILD_SLIDES): slides_build builds the target, then each
# PDF is checked for its page count, its figures and overfull boxes (check_pdf.sh). Change the counts
# here when a frame, an overlay step or a figure is added.
set(slides_pages 100)
set(slides_images 27)
if(SKINNING_BUILD_TESTS)
  if(slides_found)
    add_test(NAME slides_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target slides)
    set_tests_properties(slides_build PROPERTIES FIXTURES_SETUP slides TIMEOUT 1200)
    foreach(language ${languages})
      add_test(NAME slides_${language}_pdf
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_pdf.sh ${CMAKE_CURRENT_BINARY_DIR}/slides-${language}.pdf
                ${slides_pages} ${slides_images} ${CMAKE_CURRENT_BINARY_DIR}/slides-${language}.log)
      set_tests_properties(slides_${language}_pdf PROPERTIES FIXTURES_REQUIRED slides)
    endforeach()
  else()
    add_test(NAME slides_build COMMAND ${CMAKE_COMMAND} -E echo
      "Slides skipped: latexmk or lualatex not found; scripts/install-deps.sh --slides installs them")
    set_tests_properties(slides_build PROPERTIES SKIP_REGULAR_EXPRESSION "Slides skipped")
  endif()
endif()
