<?xml version="1.0" encoding="UTF-8"?>
<testsuites>
  <testsuite name="dpcheck.gates" package="dpcheck" id="0" timestamp="2024-09-17T12:00:00" hostname="dpcheck" tests="5" failures="1" errors="0" skipped="0" time="0">
    <properties>
      <property name="seed" value="20240917"/>
      <property name="commit" value="e980f1b6c2d3a4b5c6d7e8f90123456789abcdef"/>
      <property name="dirty" value="true"/>
      <property name="candidate" value="exact_dp"/>
      <property name="case_name" value="STS-1 DP fix &lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39; `t` δ ε"/>
      <property name="change_request" value="CR-79-0043 | rev. A"/>
      <property name="cases" value="200"/>
      <property name="config_source" value="configs/sts1 | δ.json"/>
      <property name="config_sha256" value="3b7f0c3e6a1d2b4c5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f708192a3b4c5"/>
      <property name="date_utc" value="2024-09-17T12:00:00Z"/>
      <property name="tool_version" value="0.1.0"/>
      <property name="verdict" value="fail"/>
    </properties>
    <testcase name="self-check: memo reproduced" classname="gate" time="0"/>
    <testcase name="self-check: oracle certified" classname="gate" time="0"/>
    <testcase name="self-check: every mutant caught" classname="gate" time="0"/>
    <testcase name="candidate: exact_dp" classname="gate" time="0"/>
    <testcase name="baseline" classname="gate" time="0">
      <failure message="gate failed: R-REGRESS-1: accuracy.exact_dp.f32.max_err_ulps regressed" type="gate-failed">R-REGRESS-1: accuracy.exact_dp.f32.max_err_ulps regressed</failure>
    </testcase>
    <system-out>FINDING F-1 Eq. (1) is not the direction-error maximum (contradicts the memo): At δ = 0.002 rad the direction error reaches 2.6667e-9 rad at V3 = 0.31, above eq. (1)&#39;s 2.66666026668e-9 rad at V3 = 0; both are below 6e-4 arcsec, so the memo&#39;s conclusion (&quot;insignificant&quot;) stands.
FINDING F-2 approx_dp makes the LOS rate test 58.9% less sensitive (agrees with the memo): λ = 0.0651589 deg/s at δ = 0.002 rad against λ ideal = 0.041 deg/s: 58.924% greater (memo: 59%).
</system-out>
    <system-err></system-err>
  </testsuite>
  <testsuite name="dpcheck.gated" package="dpcheck" id="1" timestamp="2024-09-17T12:00:00" hostname="dpcheck" tests="8" failures="1" errors="0" skipped="1" time="0">
    <properties>
      <property name="seed" value="20240917"/>
      <property name="commit" value="e980f1b6c2d3a4b5c6d7e8f90123456789abcdef"/>
      <property name="dirty" value="true"/>
      <property name="candidate" value="exact_dp"/>
      <property name="case_name" value="STS-1 DP fix &lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39; `t` δ ε"/>
      <property name="change_request" value="CR-79-0043 | rev. A"/>
      <property name="cases" value="200"/>
      <property name="config_source" value="configs/sts1 | δ.json"/>
      <property name="config_sha256" value="3b7f0c3e6a1d2b4c5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f708192a3b4c5"/>
      <property name="date_utc" value="2024-09-17T12:00:00Z"/>
      <property name="tool_version" value="0.1.0"/>
      <property name="verdict" value="fail"/>
    </properties>
    <testcase name="R-MEMO-3 memo.eq3" classname="oracle" time="0"/>
    <testcase name="R-MEMO-5 memo.eq5" classname="oracle" time="0"/>
    <testcase name="R-MEMO-1 prop.direction_error_max" classname="oracle" time="0"/>
    <testcase name="R-LOS-SENS-1 prop.los_sensitivity [plan SCALAR]" classname="exact_dp" time="0"/>
    <testcase name="R-COS-1 prop.cosine_le_one [plan SCALAR]" classname="exact_dp" time="0"/>
    <testcase name="R-REGRESS-1 baseline.compare [plan SCALAR]" classname="exact_dp" time="0">
      <failure message="expected: |current − baseline| ≤ per-metric tolerance; measured: accuracy.exact_dp.f32.max_err_ulps: 0.5 → 0.75; margin: −0.15 ulps; tolerance: 0.1 ulps (half the rounding of one operation)" type="requirement-failed">No metric regresses against the baseline run
source: issue: baseline regression
method: analysis
1 of 2 metrics regressed: accuracy.exact_dp.f32.max_err_ulps</failure>
    </testcase>
    <testcase name="R-GEO-1 prop.geo_stretch [plan SCALAR]" classname="exact_dp" time="0">
      <skipped message="not shown in hfp32: prop.geo_stretch not resolvable in hfp32: allowance at least the effect sought (chain_vector 1.37e-04 in hfp32 is at least the stretch 2.00e-06)"/>
    </testcase>
    <testcase name="R-CFG-1 &lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39; `t` δ ε &lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39; `t` δ ε [plan SCALAR]" classname="exact_dp" time="0"/>
    <system-out>FINDING R-MEMO-1 [oracle]: expected: ε(V) ≤ eq. (1) for all unit V; measured: ε = 2.6667e-9 rad at V3 = 0.31; margin: −1.2e-15 rad; tolerance: half a unit in the memo&#39;s last printed digit — F-1: the maximum is not at V3 = 0; see Findings.
</system-out>
    <system-err></system-err>
  </testsuite>
  <testsuite name="dpcheck.evaluated" package="dpcheck" id="2" timestamp="2024-09-17T12:00:00" hostname="dpcheck" tests="6" failures="0" errors="0" skipped="4" time="0">
    <properties>
      <property name="seed" value="20240917"/>
      <property name="commit" value="e980f1b6c2d3a4b5c6d7e8f90123456789abcdef"/>
      <property name="dirty" value="true"/>
      <property name="candidate" value="exact_dp"/>
      <property name="case_name" value="STS-1 DP fix &lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39; `t` δ ε"/>
      <property name="change_request" value="CR-79-0043 | rev. A"/>
      <property name="cases" value="200"/>
      <property name="config_source" value="configs/sts1 | δ.json"/>
      <property name="config_sha256" value="3b7f0c3e6a1d2b4c5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f708192a3b4c5"/>
      <property name="date_utc" value="2024-09-17T12:00:00Z"/>
      <property name="tool_version" value="0.1.0"/>
      <property name="verdict" value="fail"/>
    </properties>
    <testcase name="R-LOS-SENS-1 prop.los_sensitivity" classname="approx_dp" time="0">
      <skipped message="evaluated, not gated: fails: expected: λ ≤ 1.01 × 0.041 deg/s = 0.04141 deg/s; measured: 0.0651589 deg/s; margin: −0.0237489 deg/s; tolerance: 1% of λ ideal (memo&#39;s resolution of Figure 3)"/>
    </testcase>
    <testcase name="R-LOS-SENS-1 prop.los_sensitivity" classname="unitized_endpoints" time="0"/>
    <testcase name="R-COS-1 prop.cosine_le_one" classname="approx_dp" time="0">
      <skipped message="evaluated, not gated: fails: expected: U·V ≤ 1 | for all unit U, V (|U| = |V| = 1); measured: max U·V = 1.000004; margin: −4.0e-6; tolerance: 0 ulps: a cosine above 1 is the memo&#39;s anomaly"/>
    </testcase>
    <testcase name="R-NORM-1 prop.unit_norm" classname="unitized_endpoints" time="0">
      <skipped message="not evaluated: scalar mp skipped: --cases 0 for the 50-digit type"/>
    </testcase>
    <testcase name="plan DOUBLE: R-LOS-SENS, R-LOS-CHAIN" classname="exact_dp" time="0"/>
    <testcase name="prop.geo_stretch hfp32" classname="exact_dp" time="0">
      <skipped message="not resolvable in hfp32: allowance at least the effect sought (chain_vector 1.37e-04 in hfp32 is at least the stretch 2.00e-06)"/>
    </testcase>
    <system-out></system-out>
    <system-err></system-err>
  </testsuite>
</testsuites>
