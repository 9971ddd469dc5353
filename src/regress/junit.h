// The JUnit XML file of a suite run, so that CI systems list the cases.
#pragma once

#include <string>

#include "regress/results.h"

namespace entropic {

// One <testsuite> named after the suite file, a <testcase> per case (classname "regress",
// time in seconds); a failed case has a <failure> naming the bounds it missed, an ERROR case an
// <error> with its message; every case's metrics against its bounds are its <system-out>.
std::string junit_xml(const SuiteResult& result);

// Escapes &, <, >, " and ' for XML and HTML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace entropic
