# SPDX-License-Identifier: GPL-3.0-or-later
# Writes (or checks) a program's man page from its own --help, so the page says what the program says.
#   cmake -DPROGRAM=<path> -DNAME=headway-cli -DVERSION=0.1.0 -DOUT=<page.1> [-DCHECK=ON] -P ManPage.cmake
# For headway-cli, every command listed by `headway-cli --help` gets a section from `COMMAND --help`.
# With CHECK=ON the page is not written: the script fails when OUT differs from what it would write.
foreach(var PROGRAM NAME VERSION OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "ManPage.cmake: -D${var}=... is required")
  endif()
endforeach()

# The text of `PROGRAM args --help`, with the program's path shown as its name.
function(help_text out_var)
  execute_process(COMMAND "${PROGRAM}" ${ARGN} --help
                  OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ManPage.cmake: '${PROGRAM} ${ARGN} --help' failed (${status}): ${err}")
  endif()
  string(REPLACE "${PROGRAM}" "${NAME}" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# Text as roff that is shown as written: backslashes and minus signs escaped, no line read as a request.
function(roff_literal out_var text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out_var} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

string(TOUPPER "${NAME}" upper)
set(page ".\\\" Generated from '${NAME} --help' by cmake/ManPage.cmake (scripts/make-man-pages): do not edit.\n")
string(APPEND page ".TH ${upper} 1 \"\" \"Headway ${VERSION}\" \"User Commands\"\n")
help_text(main_help)
if(NAME STREQUAL "headway-cli")
  string(APPEND page ".SH NAME\nheadway-cli \\- pedestrian dead reckoning and heading estimation on phone recordings\n")
  string(APPEND page ".SH SYNOPSIS\n.B headway-cli\n.I COMMAND\n[\\fIoptions\\fR]\n.br\n.B headway-cli\n\\-\\-help | \\-\\-version\n")
  string(APPEND page ".SH DESCRIPTION\nHeadway's command line: it reads a recording of a phone's inertial sensors, "
                     "detects the steps, and estimates the walk with the heading methods OHD, GHD, LHD, KHD and RKHD; "
                     "it also simulates walks, reproduces the paper's tables, draws plans and exports figures. "
                     "Each command's options follow.\n")
  roff_literal(block "${main_help}")
  string(APPEND page ".SH COMMANDS\n${block}")
  string(REGEX MATCHALL "\n  [a-z][a-z-]* " lines "\n${main_help}")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" command)
    help_text(command_help ${command})
    roff_literal(block "${command_help}")
    string(APPEND page ".SS ${command}\n${block}")
  endforeach()
  string(APPEND page ".SH EXIT STATUS\n0 on success, 1 when a command fails, 2 for bad usage or unreadable input "
                     "(the message names the file and line).\n")
  string(APPEND page ".SH SEE ALSO\n.BR headway (1)\n")
else()
  string(APPEND page ".SH NAME\nheadway \\- pedestrian dead reckoning studio (the desktop application)\n")
  string(APPEND page ".SH SYNOPSIS\n.B headway\n[\\fIoptions\\fR] [\\fIfile\\fR]\n")
  string(APPEND page ".SH DESCRIPTION\nHeadway opens a recording of a phone's inertial sensors or a .headway project, "
                     "draws the walk on the building's plan with the heading methods OHD, GHD, LHD, KHD and RKHD, "
                     "and explains each step; teaching mode has guided lessons (the Teach menu, Lessons).\n")
  roff_literal(block "${main_help}")
  string(APPEND page ".SH OPTIONS\n${block}")
  string(APPEND page ".SH FILES\n.TP\n.I /usr/share/headway/\nthe sample projects and the lessons "
                     "(found relative to the program: its folder's ../share/headway)\n")
  string(APPEND page ".SH SEE ALSO\n.BR headway\\-cli (1)\n")
endif()

if(CHECK)
  file(READ "${OUT}" committed)
  if(NOT committed STREQUAL page)
    message(FATAL_ERROR "${OUT}:1: error: the man page differs from '${NAME} --help': run scripts/make-man-pages")
  endif()
  message(STATUS "${OUT} matches '${NAME} --help'")
else()
  file(WRITE "${OUT}" "${page}")
  message(STATUS "wrote ${OUT}")
endif()
