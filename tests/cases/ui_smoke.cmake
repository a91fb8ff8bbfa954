# End-to-end smoke test of `fluidbed ui` under a virtual X server: a small bed with gas, upright;
# the script takes a screenshot at 0.05 s of run time, tilts the column to 45 degrees and raises
# U, takes another at 0.6 s and quits. Checks: both screenshots are PNGs of the window size and
# not blank; with ImageMagick, the view (left) and the panels (right 420 px) each have a grey-level
# standard deviation above 0.05 (a blank or uniform area is 0); and the bed moved towards the
# lower wall
# (mean y from below 80 mm, the centre being 75 mm, to above 90 mm: tilted 45 degrees the
# loose bed slumps by about 60 mm in 0.55 s; the script runs on simulated time, so a slow
# machine or a sanitizer build only makes it take longer).
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
# OFFSCREEN: the same without X, the UI drawn by ImGui's OpenGL3 backend into an EGL pbuffer.
if(OFFSCREEN)
  set(launcher "")
  set(offscreen_flag --offscreen)
else()
  set(launcher ${XVFB_RUN} -a -s "-screen 0 1280x720x24")
  set(offscreen_flag "")
endif()
execute_process(
  COMMAND ${launcher} ${EXE} ui ${CASE} --width 1280 --height 720 ${offscreen_flag}
          --set gas.model=coupled --set gas.cells=[15,20] --set inlet.velocity=1.0
          --set column.angle_deg=0
          --script "@0.05:screenshot=${OUT}/before.png;@0.05:angle=45;@0.05:u=2.5;@0.6:screenshot=${OUT}/after.png;@0.6:quit"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fluidbed ui exited with ${rc}:\n${out}\n${err}")
endif()
foreach(shot before after)
  if(NOT EXISTS "${OUT}/${shot}.png" OR NOT EXISTS "${OUT}/${shot}.png.json")
    message(FATAL_ERROR "no ${shot}.png (+ .json):\n${out}\n${err}")
  endif()
  file(READ "${OUT}/${shot}.png" head LIMIT 24 HEX)
  string(SUBSTRING "${head}" 0 16 signature)
  string(SUBSTRING "${head}" 32 8 width_hex)
  string(SUBSTRING "${head}" 40 8 height_hex)
  math(EXPR width "0x${width_hex}")
  math(EXPR height "0x${height_hex}")
  if(NOT signature STREQUAL "89504e470d0a1a0a" OR NOT width EQUAL 1280 OR NOT height EQUAL 720)
    message(FATAL_ERROR "${shot}.png: signature ${signature}, ${width}x${height}")
  endif()
  file(SIZE "${OUT}/${shot}.png" bytes)
  # A blank 1280x720 PNG compresses to a few kB; the view + panels are > 30 kB.
  if(bytes LESS 30000)
    message(FATAL_ERROR "${shot}.png is only ${bytes} bytes: blank?")
  endif()
  find_program(CONVERT convert)
  if(CONVERT)
    foreach(area "420x690+860+0" "860x690+0+0")
      execute_process(COMMAND ${CONVERT} "${OUT}/${shot}.png" -crop ${area} -colorspace Gray
                              -format "%[fx:standard_deviation]" info:
                      OUTPUT_VARIABLE sd RESULT_VARIABLE crc)
      if(NOT crc EQUAL 0 OR NOT sd GREATER 0.05)
        message(FATAL_ERROR "${shot}.png area ${area}: grey-level standard deviation '${sd}' (blank?)")
      endif()
    endforeach()
  endif()
  file(READ "${OUT}/${shot}.png.json" json)
  string(JSON mean_y_${shot} GET "${json}" mean_y)
  string(JSON angle_${shot} GET "${json}" angle_deg)
endforeach()
if(NOT angle_before EQUAL 0 OR NOT angle_after EQUAL 45)
  message(FATAL_ERROR "angles ${angle_before} -> ${angle_after}, expected 0 -> 45")
endif()
# Upright the bed is centred (W/2 = 75 mm); after tilting it must lean on the lower wall (Y = W).
if(NOT mean_y_before LESS 0.08 OR NOT mean_y_after GREATER 0.09)
  message(FATAL_ERROR "mean particle y ${mean_y_before} m -> ${mean_y_after} m: the bed did not "
                      "move towards the lower wall after tilting")
endif()
message(STATUS "ui smoke ok: mean y ${mean_y_before} -> ${mean_y_after} m after tilting to 45 deg")
