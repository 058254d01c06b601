# Writes the man page ambient(1) from the binary's own --help texts (script mode):
#   cmake -DAMBIENT=path/to/ambient -DVERSION=x.y.z -DOUT=ambient.1 -P cmake/man_page.cmake
# The top-level help gives NAME and the command list; each command's --help (and snapshot's
# check and update) becomes a subsection, verbatim. No help2man needed.

# text -> roff: backslashes escaped, a leading . or ' made literal
function(roff_escape text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(help_of out)
  execute_process(COMMAND ${AMBIENT} ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ambient ${ARGN} --help exited ${rc}")
  endif()
  string(REPLACE "${AMBIENT}" "ambient" text "${text}")  # the usage line names the binary as run
  roff_escape("${text}" text)
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

execute_process(COMMAND ${AMBIENT} --help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ambient --help exited ${rc}")
endif()
# the first line is the one-line description; the commands are listed under "Subcommands:"
string(REGEX MATCH "^[^\n]*" description "${top}")
string(REGEX REPLACE "^ambient: *" "" description "${description}")
string(REGEX MATCH "[Ss][Uu][Bb][Cc][Oo][Mm][Mm][Aa][Nn][Dd][Ss]:\n(.*)" commands_block "${top}")
string(REGEX MATCHALL "\n  [a-z][a-z-]*" commands "\n${CMAKE_MATCH_1}")

roff_escape("${description}" description)
set(page ".TH AMBIENT 1 \"\" \"ambient ${VERSION}\" \"User Commands\"
.SH NAME
ambient \\- ${description}
.SH SYNOPSIS
.B ambient
\\fICOMMAND\\fR [\\fIOPTIONS\\fR]
.SH DESCRIPTION
Simulates mechanical systems coupled through an ambient medium and renders scenes (TOML files)
headless into PNG stills, figures, PDF/SVG and MP4 videos. The example scenes are installed in
/usr/share/ambient/scenes, the documentation in /usr/share/doc/ambient.
.SH COMMANDS
")
foreach(cmd IN LISTS commands)
  string(STRIP "${cmd}" cmd)
  help_of(text ${cmd})
  string(APPEND page ".SS ${cmd}\n.nf\n${text}.fi\n")
  if(cmd STREQUAL "snapshot")
    foreach(sub check update)
      help_of(text snapshot ${sub})
      string(APPEND page ".SS snapshot ${sub}\n.nf\n${text}.fi\n")
    endforeach()
  endif()
endforeach()
string(APPEND page ".SH EXIT STATUS
0 success; 1 images differ (compare, snapshot check); 2 bad input (scene, option, manifest);
3 the simulation failed; 4 rendering or writing failed; 128+N stopped by signal N.
.SH SEE ALSO
/usr/share/doc/ambient/commands.md, /usr/share/doc/ambient/testing.md
")
file(WRITE ${OUT} "${page}")
