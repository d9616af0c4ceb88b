# ROS 2 type hashes (RIHS01, REP 2011) of the wire types, computed at configure time from the .msg
# definitions the way rosidl_generator_type_description computes them: each field's type id,
# capacity, string capacity and nested type name as JSON, with every type it references sorted
# by name, hashed with SHA-256. rmw_cyclonedds_cpp (Jazzy) announces a topic's hash in each
# endpoint's USER_DATA ("typehash=RIHS01_...;"), reads it back from every endpoint it discovers,
# and warns for each one that has none; ros2 topic info -v shows it. Ros2.idl checks these hashes
# against rosidl's own.
#
#   rdh_type_hashes(OUT header.h PACKAGE pkg MSG_DIR dir [EXTRA "pkg/msg/Name|definition" ...])
# writes `header.h` with kTypeHashes, {DDS type name, hash} for every message of MSG_DIR/*.msg
# (package `pkg`) and of each EXTRA definition (fields separated by ';').

# The FieldType ids of type_description_interfaces.
set(_rdh_field_type_int8 2)
set(_rdh_field_type_uint8 3)
set(_rdh_field_type_char 3)  # msg char is IDL uint8
set(_rdh_field_type_int16 4)
set(_rdh_field_type_uint16 5)
set(_rdh_field_type_int32 6)
set(_rdh_field_type_uint32 7)
set(_rdh_field_type_int64 8)
set(_rdh_field_type_uint64 9)
set(_rdh_field_type_float32 10)
set(_rdh_field_type_float64 11)
set(_rdh_field_type_bool 15)
set(_rdh_field_type_byte 16)
set(_rdh_field_type_string 17)
set(_rdh_field_type_wstring 18)

# The "fields" JSON list of one definition (its lines, comments and constants left out), and the
# nested types it names, in `fields_var` and `nested_var`.
function(_rdh_msg_fields pkg text fields_var nested_var)
  string(REGEX REPLACE "#[^\n]*" "" text "${text}")  # comments first: they may hold ';'
  string(REPLACE ";" "\n" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(field_list "")
  set(nested "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "#.*" "" line "${line}")
    string(STRIP "${line}" line)
    if(line STREQUAL "")
      continue()
    endif()
    string(REGEX MATCH "^([A-Za-z0-9_/]+)(<=([0-9]+))?(\\[(<=)?([0-9]*)\\])?[ \t]+([A-Za-z0-9_]+)(.*)$"
           matched "${line}")
    if(NOT matched)
      message(FATAL_ERROR "type hash: cannot read the field '${line}' of ${pkg}")
    endif()
    set(base "${CMAKE_MATCH_1}")
    set(string_bound "${CMAKE_MATCH_3}")
    set(array "${CMAKE_MATCH_4}")
    set(bounded "${CMAKE_MATCH_5}")
    set(size "${CMAKE_MATCH_6}")
    set(name "${CMAKE_MATCH_7}")
    set(rest "${CMAKE_MATCH_8}")
    string(STRIP "${rest}" rest)
    if(rest MATCHES "^=")  # a constant, not a field
      continue()
    endif()
    set(capacity 0)
    set(string_capacity 0)
    set(nested_name "")
    if(DEFINED _rdh_field_type_${base})
      set(id ${_rdh_field_type_${base}})
    else()
      set(id 1)  # a nested type
      if(base MATCHES "/")
        string(REPLACE "/" "/msg/" nested_name "${base}")
      else()
        set(nested_name "${pkg}/msg/${base}")
      endif()
      list(APPEND nested "${nested_name}")
    endif()
    if(NOT string_bound STREQUAL "")
      set(string_capacity ${string_bound})
      if(base STREQUAL "string")
        set(id 21)
      else()
        set(id 22)
      endif()
    endif()
    if(NOT array STREQUAL "")
      if(size STREQUAL "")
        math(EXPR id "${id} + 144")  # unbounded sequence
      elseif(bounded STREQUAL "")
        math(EXPR id "${id} + 48")  # array
        set(capacity ${size})
      else()
        math(EXPR id "${id} + 96")  # bounded sequence
        set(capacity ${size})
      endif()
    endif()
    list(APPEND field_list "{\"name\": \"${name}\", \"type\": {\"type_id\": ${id}, \"capacity\": ${capacity}, \"string_capacity\": ${string_capacity}, \"nested_type_name\": \"${nested_name}\"}}")
  endforeach()
  list(JOIN field_list ", " fields)
  set(${fields_var} "[${fields}]" PARENT_SCOPE)
  set(${nested_var} "${nested}" PARENT_SCOPE)
endfunction()

function(rdh_type_hashes)
  cmake_parse_arguments(ARG "" "OUT;PACKAGE;MSG_DIR" "EXTRA" ${ARGN})
  set(types "")
  file(GLOB msgs "${ARG_MSG_DIR}/*.msg")
  foreach(msg IN LISTS msgs)
    get_filename_component(name "${msg}" NAME_WE)
    file(READ "${msg}" text)
    set(t "${ARG_PACKAGE}/msg/${name}")
    list(APPEND types "${t}")
    _rdh_msg_fields("${ARG_PACKAGE}" "${text}" _fields_${name}_${ARG_PACKAGE} _nested)
    set(fields_${t} "${_fields_${name}_${ARG_PACKAGE}}")
    set(nested_${t} "${_nested}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${msg}")
  endforeach()
  foreach(extra IN LISTS ARG_EXTRA)
    string(REPLACE "|" ";" parts "${extra}")
    list(GET parts 0 t)
    list(SUBLIST parts 1 -1 definition)
    string(REGEX MATCH "^[^/]+" pkg "${t}")
    list(APPEND types "${t}")
    _rdh_msg_fields("${pkg}" "${definition}" _fields _nested)
    set(fields_${t} "${_fields}")
    set(nested_${t} "${_nested}")
  endforeach()
  set(rows "")
  foreach(t IN LISTS types)
    # Every type `t` references, directly or not, sorted by name.
    set(refs "")
    set(queue ${nested_${t}})
    while(queue)
      list(POP_FRONT queue r)
      if(NOT r IN_LIST refs)
        if(NOT DEFINED fields_${r})
          message(FATAL_ERROR "type hash: ${t} names ${r}, which is not defined")
        endif()
        list(APPEND refs "${r}")
        list(APPEND queue ${nested_${r}})
      endif()
    endwhile()
    list(SORT refs)
    set(referenced_list "")
    foreach(r IN LISTS refs)
      list(APPEND referenced_list "{\"type_name\": \"${r}\", \"fields\": ${fields_${r}}}")
    endforeach()
    list(JOIN referenced_list ", " referenced)
    set(json "{\"type_description\": {\"type_name\": \"${t}\", \"fields\": ${fields_${t}}}, \"referenced_type_descriptions\": [${referenced}]}")
    string(SHA256 hash "${json}")
    string(REPLACE "/msg/" "::msg::dds_::" dds "${t}")
    string(APPEND rows "    {\"${dds}_\", \"RIHS01_${hash}\"},\n")
  endforeach()
  file(CONFIGURE OUTPUT "${ARG_OUT}" CONTENT "// Generated by idl/type_hashes.cmake from the .msg definitions: do not edit.
#pragma once
#include <string_view>
#include <utility>

namespace rdh::msgs {

// {DDS type name, ROS 2 type hash (RIHS01)} of every wire type.
inline constexpr std::pair<std::string_view, std::string_view> kTypeHashes[] = {
${rows}};

}  // namespace rdh::msgs
" @ONLY)
endfunction()
