#pragma once
// junit.xml for CI test reporters (GitLab, Jenkins, GitHub), valid against the Ant JUnit
// schema (../shared/schemas/junit.xsd, the strictest common form).
//
// Layout: a <testsuites> root with three suites, each carrying the run's seed, commit and
// configuration hash in its <properties>:
//   dpcheck.gates      one testcase per gate (classname "gate"); a failed gate is a <failure>.
//   dpcheck.gated      one testcase per gating requirement row (candidate and self-checks);
//                      a failed requirement is a <failure> with expected, measured, margin
//                      and tolerance in its message.
//   dpcheck.evaluated  one testcase per requirement row of the variants that are evaluated
//                      but not gated. A failure there is reported as <skipped> with the same
//                      message: the variant is known not to meet the requirement, the gate
//                      does not depend on it, and the reporters' failure count must agree
//                      with the exit code a pipeline gates on.
// Testcase names start with the requirement id; classname is the variant. A row judged a
// finding (a memo claim dpcheck does not reproduce, recorded rather than gated) is a
// passing testcase listed in its suite's <system-out>, with the run's findings; a row not
// evaluated is <skipped>. Times are 0 and the hostname is "dpcheck": wall time and host
// would make two runs of the same inputs differ.
#include <string>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The JUnit XML. Pure. Throws std::invalid_argument if provenance.date_utc does not start
/// with YYYY-MM-DDTHH:MM:SS (the schema's timestamp, which has no zone suffix).
std::string to_junit_xml(const RunRecord& r);

}  // namespace dpcheck::reports
