<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>casefile</name>
    <message>
        <source>undefined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 computed results when the case was saved; today it fails: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: it failed when the case was saved with %2 (%3); today it computes results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the recorded output &quot;%2&quot; is no longer computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 was %3 with %4, today it is %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the band of %2 was %3 with %4, today it is %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the output &quot;%2&quot; was not recorded by %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this is not a regular file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is %1 MiB, larger than the %2 MiB a case file may have</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the case cannot be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the case cannot be saved: it would be %1 MiB, larger than the %2 MiB a case file may have (make the attachments smaller)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found null</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found the number %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found the text %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found an array</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an object {…}, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an array […], %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 items, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the text is not valid Unicode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 characters, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a text &quot;…&quot;, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, found %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown field %1 (the fields here are: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the required field &quot;%1&quot; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the required field &quot;kind&quot; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;text&quot;, &quot;annex&quot;, &quot;measured&quot; or &quot;none&quot;, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>basis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 outputs, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>output %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected both &quot;min&quot; and &quot;max&quot;, or neither</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a non-empty error code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown form %1 (the forms are: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown parameter %1 of form %2 (its parameters are: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the input &quot;%1&quot; (%2) is missing: a case file gives every input of the form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recorded results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a date YYYY-MM-DD (or &quot;&quot;), found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>metadata, examiner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;scene-diagram&quot;, &quot;supplementary&quot; or &quot;other&quot;, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the attachment is larger than %1 MiB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected the data in base64 (RFC 4648, standard alphabet, padded, no line breaks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line %1, column %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the field %1 is given twice in the same object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the document is nested more than %1 levels deep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an object is not closed with } (is the file truncated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected : after a field name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an array is not closed with ] (is the file truncated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected , or a closing bracket</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a value (text, number, true, false, null, object or array)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file ends inside a number (is it truncated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a valid finite number (NaN, Infinity and numbers beyond ±1.8e308 or below 2.2e-308 are not allowed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid escape sequence in a text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the text is not valid UTF-8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a text is not closed with &quot; (is the file truncated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an object {…} (is the file empty?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the document is nested too deeply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the document is too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected text after the end of the document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not valid JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>metadata</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 examiners, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected the examiner&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the list of calculations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 calculations, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown form %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown parameter %1 of form %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the input is given twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a choice {&quot;choice&quot;: …} (one of %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown choice %1 (the choices are: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number {&quot;value&quot;: n} or a range {&quot;min&quot;: a, &quot;max&quot;: b}, found a choice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected finite numbers for &quot;min&quot; and &quot;max&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected min ≤ max, found min %1 &gt; max %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected the basis as text (use kind &quot;none&quot; for no basis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown Annex B table %1 (the tables are B.1 to B.5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>table %1 has rows 0 to %2, found %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>table %1 has columns 0 to %2, found %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>table %1 has no value in row %2, column %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the list of attachments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 attachments, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>attachment %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the attachment is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the data is not a PNG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the data is not a JPEG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;image/png&quot;, &quot;image/jpeg&quot; or &quot;text/plain&quot;, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a scene diagram must be a PNG or JPEG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is larger than %1 MiB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a valid JSON document: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a CrashSpeed case file (a JSON object with &quot;format&quot;: &quot;%1&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this is not a CrashSpeed case file: expected &quot;format&quot;: &quot;%1&quot;, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the required field &quot;version&quot; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (written by CrashSpeed %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this case file has format version %1%2; this CrashSpeed %3 reads format version %4 and older. Open it with a newer CrashSpeed; it has not been changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>written_by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a date and time YYYY-MM-DDTHH:MM:SSZ, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recovery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>attachment %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1 (%2), input %3: the value %4 lies outside the Annex B cell it cites (%5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 inputs, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the required field &quot;distribution&quot; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;uniform&quot;, &quot;normal&quot; or &quot;triangular&quot; (an input that is not listed is fixed), found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, correlation %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>uncertainty set-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an uncertainty set-up needs format version 2 (this file says version %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected 1 to %1 percentiles, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a choice cannot be uncertain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this form does not use the input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the inputs are given twice or out of the form&apos;s order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected finite numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a fixed input is not listed (it keeps its value)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 correlations, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a normal input of the set-up: only normal inputs can be correlated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an input cannot be correlated with itself</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a correlation strictly between −1 and 1, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pair %1, %2 is given twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a file name of 1 to %1 characters without / or \, control or bidirectional characters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it is a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it is not a regular file (a device or a pipe), and CrashSpeed replaces only regular files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the folder %1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no temporary file could be created beside it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file was not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file on the disk has %1 bytes, not the %2 written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected {&quot;value&quot;: n}, {&quot;min&quot;: a, &quot;max&quot;: b}, {&quot;choice&quot;: &quot;id&quot;} or {&quot;link&quot;: …}; none of them is given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected only one of &quot;value&quot;, &quot;min&quot;/&quot;max&quot;, &quot;choice&quot; and &quot;link&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a linked input needs format version 3 (this file says version %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a calculation of this case, 1 to %1, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1 (%2) has no output %3 (its outputs are: %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of calculation %2 is in %3 but the input is in %4; a link joins quantities of the same unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a linked input cannot be uncertain: each sample takes the upstream calculation&apos;s output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>takes its inputs through a chain of %1 calculations; at most %2 can be chained</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>core</name>
    <message>
        <source>%1 expects %2 inputs, got %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a choice and cannot be a range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part of the input ranges has no physical solution (%1 of %2 points searched): the bands cover only the part that has one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1 = v0 cosθ t1 + g sinα t1²/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1 = v0 cosθ t1 − g sinα t1²/2, as eq. (8) gives; Fig. 2&apos;s s1 = 9.90 m needs the minus sign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 2, vy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vy = 10.78 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vy = v0 sinθ − g cosα t1 = −19.79 km/h (−5.498 m/s), which Fig. 2&apos;s own vxp = 7.39 m/s needs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (38)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(s1 p + h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(1+p²)(sP − s0 − μh)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(s1 + p h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(sP − s0 − μh), from equating eqs. (36) and (23)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (42)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B_θ contains a stray factor h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the coefficients are derived from the corrected eq. (38); eq. (43) follows from it at θ = 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eqs. (45)–(46)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficients of the quartic partly garbled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the quartic is the corrected eq. (38) with tanθ = μ, expanded (Fig. 8: a0..a4 = 96.432, 83.379, −340.03, −99.674, 95.12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (55)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ = {μ[sP−s0−(2μ+p)h] − [(2μ+p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ = μ{[sP−s0−(2μ+p)h] − [(μ+2p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)], which equals the finite-difference derivative of eq. (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ = 0.213, COV out 0.065, vc0 min/max 46.77 / 53.22 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ = 0.272, c_v = 0.0667, vc0 min/max 46.66 / 53.33 km/h (consequence of B6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (49)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c_v = sqrt(Σ (f_k c_k)²) / f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c_v = sqrt(Σ (f_k c_k)²): the sensitivity coefficients f_k are already relative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Table 1 caption</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s0 = 2 m, η = 0.95, h = 1.1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the table is reproduced by s0 = 1 m, η = 1.0, h = 1.0 m (μ = 0.6, p = 0, mc = 1542 kg, mp = 80 kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Table 2 caption</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mc = 1500 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the table is reproduced by mc = 1460 kg, mp = 80 kg, η = 1.0, h = 1 m, s0 = 1 m, p = 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Table 6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reproduced exactly as captioned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Table 7 caption</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h = 1.1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the table is reproduced with h = 1.0 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Table 8 row 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ = 0.37, 22.95 / 24.48 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 8 labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“vc0 max 13.61 m/s, 48.99 km/h” labelled as a launch speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>that row is the vehicle impact speed maximum vc0_max = 48.99 km/h, from eq. (30) with the quartic&apos;s μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) §2.1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>g = 9.8 m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the spreadsheets use g = 9.81 m/s², the default of the throw forms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)] / [(1 + μ tanθ)√(1 + p²)]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)/√(1 + p²)] / (1 + μ tanθ), which equals eq. (21) since sinα + μ cosα = (p + μ)/√(1 + p²); Fig. 3&apos;s v0 = 11.85 m/s needs it (the printed form gives 11.83 m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 6, rider term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_p·sqrt(2gμ_p)·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_p·sqrt(2g)·μ_p·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h)) (and likewise with sinθ_p): the rider&apos;s throw speed of row 9</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 11</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = sqrt(2gf(sqrt(h + x/f) − sqrt(h))) × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = sqrt(2g)·f·(sqrt(h + x/f) − sqrt(h)) × 3.6: as printed the units do not come out as a speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 rows 3, 4, 7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angles “单位为度 (rad)”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angles are entered in degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = sqrt(2gφks)·sinθ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used as printed; it ignores the masses, so it is a lower bound for the two-wheeler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 14 note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“experimental formula”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>11.27 = 3.6·sqrt(9.8): the exact formula of a 45° projectile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 5 note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>valid for motorcycles of 90–219 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside that range the result is given with a warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 5.1.2.2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ω′ “千米每小时（rad/s）”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>弧度每秒 (rad/s); no formula is affected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table B.1 header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>garbled header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>surface × {dry, wet} × {below 48 km/h, above 48 km/h}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table B.3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“丰田” (Toyota) motorcycle models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shown as printed; the source probably means another maker, as Toyota makes no motorcycles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2 is not a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: choice number %2 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>too many inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no finite value for these inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined for these inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CONSTANTS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>INPUT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OUTPUT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SENSITIVITY</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>COEFFICIENTS OF VARIATION</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acceleration of gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravitational acceleration; the paper&apos;s spreadsheets use 9.81 (erratum B15)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the striking vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of pedestrian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the pedestrian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vehicle impact speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>car-pedestrian launch factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian impact factor: launch speed over the common post-impact speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>contact time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time the pedestrian stays in contact with the vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>contact distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance travelled while in contact with the vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of pedestrian COG at launch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch height of the pedestrian&apos;s centre of gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle of launch relative to x axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian launch angle, measured from the road surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade = tan α</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade, positive uphill in the direction of travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of friction over sliding distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian-ground friction coefficient (GB/T 33195 Table B.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total throw distance, from first contact to the pedestrian&apos;s rest position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance to impact with ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance from first contact to the pedestrian&apos;s first ground impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated coefficient of variation of this input, used in eq. (49)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ = %1 cannot stop the pedestrian on a %2 % grade: μ must exceed −p = %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sp = %1 m is too short: the throw distance must exceed s0 + μ·h = %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pedestrian stops at landing (eq. (12) gives v_x+ ≤ 0): there is no sliding phase, and the throw model&apos;s sliding assumption does not hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The flying distance is negative: the pedestrian lands behind the launch point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>common post-impact speed, eq. (3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian launch speed, eq. (4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flying time, eq. (9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flying distance, eq. (10) with erratum B1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal velocity at ground impact, eq. (7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical velocity at ground impact, eq. (7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal velocity after ground impact, eq. (12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding time, eq. (17)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding distance, eq. (18)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total throw time, eq. (2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total throw distance, eq. (1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysis of pedestrian throw distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0 = η·v_C0/(1 + m_P/m_C); t1 = [v_P0 sinθ + √(v_P0² sin²θ + 2gh cosα)]/(g cosα); s1 = v_P0 cosθ·t1 − g sinα·t1²/2; v_x+ = v_x + μ v_y; s2 = (v_x+)²/[2g(sinα + μ cosα)]; s_P = s0 + s1 + s2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flying time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flying distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>impact time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>impact distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal velocity at impact with ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical velocity at impact with ground (negative = downwards)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial horizontal velocity after impact with ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pedestrian is a mass point launched from height h; air resistance is neglected; the impact with the ground is plastic with Coulomb friction (Batista 2008, §2.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road grade p = tan α, positive uphill.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ = %1° is too steep downwards: eq. (23) needs 1 + μ·tanθ &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The coefficient of variation is 1 or more: the lower bound vc0·(1 − c_v) is not meaningful</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw distance less contact and landing terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian launch speed, eq. (23)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vehicle impact speed, eq. (24)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation, eq. (49) with erratum B8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconstruction from the throw distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(s_P − s0 − μh)/√(1 + p²)] / (1 + μ tanθ) (21, 23; erratum B16); v_C0 = (1 + m_P/m_C)·v_P0/η; c_v = √Σ(f_k c_k)²; v_C0 min/max = v_C0(1 ∓ c_v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, lower bound vc0·(1 − c_v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, upper bound vc0·(1 + c_v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of the result, eq. (49)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to h, eq. (50)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to sp, eq. (51)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to s0, eq. (52)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to p, eq. (53)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to θ, eq. (54)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensitivity to μ, eq. (55) corrected (erratum B6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For p = 0 and s0 = 0, eq. (23) is the Searle formula.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensitivity coefficients are relative: f_k = (ξ_k / v_P0)·∂v_P0/∂ξ_k; they hold for v_C0 as well, which is proportional to v_P0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ* is undefined for μ ≥ 1 (eq. (29)): u_θ &lt; 1 for every angle, and the maximum is at θ = 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The maximum holds for launch angles up to θ* (eq. (30)); steeper launches could need up to 1/μ times more (eq. (31))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle of the minimum, eq. (32)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimal angle factor, eq. (33)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grade factor, eq. (26)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconstruction from the throw distance (Searle method)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0 min = √[2g(μ + p)(s_P − s0 − μh) / ((1 + μ²)√(1 + p²))] (34); v_P0 max = √[2g(μ + p)(s_P − s0 − μh)/√(1 + p²)] (30); θ* = arctan[2μ/(1 − μ²)] (29)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle of launch of the minimum, tanθ = μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>critical launch angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian, minimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, minimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian, maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Searle method brackets the launch speed over the unknown launch angle: the minimum at tanθ = μ, the maximum at θ = 0 (or θ = θ*).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s_ground = %1 m must exceed the contact distance s0 = %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sp = %1 m is shorter than the distance to the first ground impact s_ground = %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient A of the quadratic (39) in tanθ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient B of the quadratic (39) in tanθ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient C of the quadratic (39) in tanθ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>discriminant B² − 4AC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No launch angle reconciles the flying distance %1 m with the throw distance %2 m for μ = %3 (eq. (39) has no admissible root)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined: eq. (39) has only one admissible root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconstruction with known flying distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A tan²θ + B tanθ + C = 0 (39) from (s1 + p h)²(1 + μ tanθ)² = 4(p + μ)(s1 tanθ + h)(1 − p tanθ)(s_P − s0 − μh) (38, erratum B3); v_P0 = (s1 + p h)√{g(1 + tan²θ)/[2(s1 tanθ + h)(1 − p tanθ)√(1 + p²)]} (36)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian for the other root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle for the other root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quartic coefficient a0, eq. (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quartic coefficient a1, eq. (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quartic coefficient a2, eq. (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quartic coefficient a3, eq. (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quartic coefficient a4, eq. (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eq. (43) gives μ = %1 ≥ 1, an unrealistic friction coefficient: the paper recommends its maximum only when μ &lt; 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconstruction with known flying distance (Searle method)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ_min: smallest positive root of a0μ⁴ + a1μ³ + a2μ² + a3μ + a4 = 0, eq. (38) with tanθ = μ (errata B3, B5); v_C0 min from (34) and v_C0 max from (30) with μ_min; μ at θ = 0 from (43)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of friction over sliding distance (quartic root)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle, tanθ = μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian, minimum (34)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, maximum (30) with the quartic&apos;s μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of friction for a horizontal launch, eq. (43)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed of pedestrian, horizontal launch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>initial speed of vehicle, horizontal launch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“θ = μ” in §3.3 of the paper means tanθ = μ.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravitational acceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravitational acceleration; GB/T 33195 prescribes 9.8 m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not used: this row is an empirical formula in km/h that contains no g; the input is kept only for a uniform interface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the car on the road (measured at the scene, 7.5.1, or from Table B.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor: 1 when all wheels brake; 0.5 for a four-wheeled vehicle braking one front and one rear wheel (7.5.2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance after the impact, from the tyre or scrape marks (7.5.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slip deflection angle, in degrees (erratum G3): the angle between the direction of travel before the impact and the line from the centre of mass at impact to the centre of mass at rest (7.5.7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angles are entered in degrees: the standard&apos;s label “单位为度 (rad)” contradicts itself (erratum G3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2 km/h is negative: the inputs are inconsistent (check the plastic deformation, the slide distances and the direction after the impact)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fall time from the height h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flight distance before the first ground contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance on the ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x10 = %1 m exceeds x11 = %2 m: the minimum plastic deformation x10 must not exceed the maximum x11</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y11 = %1 m: with shape a1 (Fig. A.1) x1 = y10/y11 × (x10 + x11)/2 needs a width of the deformed side y11 &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y11 = %1 m is too small: x1 = y10/y11 × (x10 + x11)/2 has no finite value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y10 = %1 m exceeds the width of the deformed side y11 = %2 m: with Fig. A.1 the deformed length should not exceed the width, and x1 now exceeds the mean deformation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation, Fig. A.1: y10/y11 × (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation, Fig. A.2: (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effective collision speed of car 1 (empirical, note 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effective collision speed of car 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of car 1, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of car 2, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>momentum-weighted post-impact speed (sign from note 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car-to-car frontal collision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = 105.3·x1 + [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; v2 = 105.3·x1·m1/m2 − [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; Fig. A.1: x1 = y10/y11 × (x10 + x11)/2; Fig. A.2: x1 = (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of car 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of car 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of car 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of car 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of car 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of car 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of car 1 after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of car 2 after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimum plastic deformation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimum plastic deformation (residual crush) of the deformed front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum plastic deformation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum plastic deformation (residual crush) of the deformed front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length from the minimum to the maximum deformation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length from the point of minimum to the point of maximum plastic deformation; used only with shape a1 (Fig. A.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>width of the deformed side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>width of the deformed side of the car; used only with shape a1 (Fig. A.1), where it must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deformation shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shape of the deformation projected on the ground: Fig. A.1 or Fig. A.2 of the standard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. A.1: x1 = y10/y11 × (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. A.2: x1 = (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motion of car 2 after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>note 2 of row 1: “−” when car 2 keeps moving in its own direction, “+” when it is carried along in car 1&apos;s direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>car 2 keeps its own direction (“−” sign)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>car 2 moves with car 1 in car 1&apos;s direction (“+” sign)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of car 1 at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of car 2 at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note 1: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in frontal collisions (105.3 km/h per metre).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note 2: take “−” when car 2 keeps moving in its original direction after the impact, “+” when car 2 moves with car 1 in car 1&apos;s direction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A negative speed means that the inputs are inconsistent; it is shown with a warning.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>common post-impact speed of the two cars</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effective collision speed of the striking car (empirical)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effective collision speed of the struck car (empirical)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car-to-car rear-end collision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 + m2·[2 × 17.9·x2/(m1 + m2) + 4.6/m1]; v2 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 − 2 × 17.9·m1·x2/(m1 + m2) − 4.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the striking car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the striking car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the striking car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the striking car after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the struck car after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rolling resistance coefficient of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation (residual crush) of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the striking car at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the struck car at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in rear-end collisions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A negative v2 means that the inputs are inconsistent; it is shown with a warning.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of the striking vehicle, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of the struck vehicle, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle-to-vehicle right-angle side collision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = [√(2gφ1k1s1)·cosα + (m2/m1)·√(2gφ2k2s2)·sinβ] × 3.6; v2 = [(m1/m2)·√(2φ1gk1s1)·sinα + √(2φ2gk2s2)·cosβ] × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the struck vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the striking vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the struck vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the striking vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the struck vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the striking vehicle after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the struck vehicle after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slip deflection angle of the striking vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slip deflection angle of the struck vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the striking vehicle at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the struck vehicle at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of the car, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>momentum factor, rider over the roof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>momentum factor, rider in front of the car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motorcycle strikes car side, car&apos;s lateral motion changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = √(2gφks)·cosθ × 3.6; rider lands in front of the struck car: v2 = [1 + m1/(m2 + mp)]·√(2gφks)·sinθ × 3.6; rider passes over its roof: v2 = (1 + m1/m2)·√(2gφks)·sinθ × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the motorcycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the rider; used only when the rider lands in front of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the car after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slip deflection angle of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motion of the rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>where the rider went: landed in front of the struck car (his mass moves with the motorcycle) or passed over its roof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rider lands in front of the struck car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rider passes over the struck car&apos;s roof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the motorcycle at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m1 = %1 kg is outside 90–219 kg, the motorcycle masses the empirical formula was derived for (note of row 5, erratum G6): the result is an extrapolation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed from the wheelbase reduction (empirical)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motorcycle strikes car side, wheelbase reduced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = (1 + m1/m2)/(1 + m1/1950) × (150D + 12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wheelbase reduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reduction of the motorcycle&apos;s wheelbase by the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: the formula applies to collisions of motorcycles of 90–219 kg with cars; outside that range the result is given with a warning (erratum G6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empirical formula in km/h: g has no effect.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Printed reading (erratum G1): the rider term uses √(2gμp) as printed, which does not reduce to the slide speed √(2gμp·sp) for h = 0 and falls as μp rises; it exceeds the consistent reading by the factor 1/√μp = %1. Use it for comparison only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>post-impact speed of the two-wheeler, from its slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw speed of the rider, printed reading (erratum G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw speed of the rider (row 9&apos;s formula, erratum G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car strikes a two-wheeler&apos;s side at its centre of mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = [m1·cosθ1·√(2gμ1s1) + mp·√(2g)·μp·cosθp·(√(h + sp/μp) − √h)]/(m1 + mp) × 3.6; v2 = [m1·sinθ1·√(2gμ1s1) + mp·√(2g)·μp·sinθp·(√(h + sp/μp) − √h) + m2·√(2gφ2k2s2)]/m2 × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the two-wheeler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient of the two-wheeler&apos;s body on the road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the fallen two-wheeler&apos;s body and the road (Table B.2: overturned motorcycle 0.55–0.7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the two-wheeler after the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw angle of the two-wheeler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle at which the two-wheeler is thrown, from its direction of travel, in degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the rider and the ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the clothed rider and the ground (Table B.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw distance of the rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance the rider travels after the impact, from the impact to his rest position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw angle of the rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle at which the rider is thrown, from the two-wheeler&apos;s direction of travel, in degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centre-of-mass height of the rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of the rider&apos;s centre of mass at the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reading of the rider term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent: the rider&apos;s throw speed of row 9, √(2g)·μp·(…) (erratum G1); printed: √(2gμp)·(…) exactly as printed, for comparison, always with a warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent reading √(2g)·μp (erratum G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as printed √(2gμp) (for comparison)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the two-wheeler at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 ignores the masses (erratum G4): it is a lower bound for the two-wheeler&apos;s speed; momentum conservation gives more unless the masses are equal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car strikes a two-wheeler&apos;s side forward of its centre of mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = √(2gφks) × sinθ × 3.6; v2 = √(2gφks) × cosθ × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slip deflection angle of the car</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the two-wheeler at the instant of the accident (lower bound)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 does not depend on the masses: it is a lower bound for the two-wheeler&apos;s speed (erratum G4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car rear-ends a bicycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1 = (m2 + m1 + mp)/m1 · √(2gφks1) × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass of the bicycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The momentum balance of the formula treats the bicycle and its rider as at rest before the impact; a bicycle moving ahead in the same direction would give a lower car speed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle strikes a pedestrian, pedestrian thrown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = √(2g) × μp × (√(h + x/μp) − √h) × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the body and the ground</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the clothed body and the ground (Table B.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>straight-line distance from the point of contact to the final rest position of the pedestrian&apos;s centre of mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centre-of-mass height of the pedestrian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of the pedestrian&apos;s centre of mass at the impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the vehicle at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The formula is that of a body launched horizontally from the height h at the vehicle&apos;s speed that then slides to rest: x = v·√(2h/g) + v²/(2gμp).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L = %1 m is too small: r = C²/(8L) + L/2 has no finite value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h = %1 m is too small: v = √(g·r·d/(2h)) × 3.6 has no finite value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Critical rollover speed of a rigid vehicle: valid only if the tyres do not slide sideways first, i.e. if the sliding adhesion coefficient φ ≥ d/(2h) = %1; with a smaller φ the vehicle slides before it reaches this speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L = %1 m exceeds half the chord C/2 = %2 m: the arc would be more than a semicircle; check the chord and the chord height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turning radius (radius of the arc mark)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rollover threshold: lateral acceleration in units of g, and the least φ for rollover before sliding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Critical rollover speed on a level road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = √(g·r·d/(2h)) × 3.6, r = C²/(8L) + L/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chord length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of a chord of the arc tyre mark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chord height (middle ordinate)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of the arc above the middle of the chord; must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>track width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>track width of the vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centre-of-mass height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of the vehicle&apos;s centre of mass; must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>critical rollover speed on a level road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r is the turning radius, the radius of the arc mark on the ground, from its chord length C and chord height L (7.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The formula gives the speed at which a rigid vehicle tips over (lateral acceleration g·d/(2h)); it holds only if the tyres do not slide first, which needs φ ≥ d/(2h).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Printed reading (erratum G2): v = √(2gf(√(h + x/f) − √h)) × 3.6 as printed has the units m^0.75/s, and its value changes with the length unit; use it for comparison only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run-off-road fall, first landing at the foot of the slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = √(2g) × f × (√(h + x/f) − √h) × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rolling resistance coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rolling resistance coefficient between the fallen car and the ground (Table B.5, 7.5.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance from the fall to the rest position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance from the point where the car left the road to the point where it stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fall height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height of the fall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reading of the formula</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent: √(2g)·f·(…), row 9&apos;s formula with f (erratum G2); printed: √(2gf(…)) exactly as printed, for comparison, always with a warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent reading √(2g)·f·(…) (erratum G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as printed √(2gf(…)) (for comparison)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car at the instant of the fall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empirical formula from frontal crash tests of cars against a concrete pole 25 cm in diameter (note of row 12): other objects, vehicles or impact configurations may give other speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed from the plastic deformation (empirical)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Car strikes a fixed object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = 67·l</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plastic deformation (residual crush) of the car&apos;s front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car before it struck the fixed object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: empirical formula from foreign frontal crash tests of cars against a concrete pole 25 cm in diameter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>i = %1 %: on this downhill grade the body cannot come to rest with μ = %2; μ + i must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient plus grade</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body slides on the road after rollover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = √(2g(μ ± i) × s) × 3.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>friction coefficient between the body and the road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding friction coefficient between the overturned body and the road (Table B.2, 7.5.5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade in percent: positive uphill, negative downhill (7.5.6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide distance of the body</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance the overturned body slides on the road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car before the rollover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill; it is entered in percent and used as a fraction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h = %1 m: a rise of −h ≥ s = %2 m cannot be reached by a 45° vault; s + h must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The formula is the take-off speed of a 45° projectile (11.27 = 3.6·√9.8, erratum G5); the standard calls it experimental and allows it to be corrected: another take-off angle gives another speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient (11.27 for g = 9.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance plus fall height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rollover or vault after striking an obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = 11.27·s/√(s ± h), 11.27 = 3.6·√g with g = 9.8 (erratum G5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance of the vault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance between the centre of mass at the impact and at the first ground contact after the rollover or vault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical distance of the fall or rise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical distance: positive for a fall, negative for a rise; s + h must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car before the rollover or vault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: experimental formula; in practice it may be corrected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>h is positive for a fall and negative for a rise (“+” and “−” of the printed s ± h).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>11.27 = 3.6·√9.8: the formula is exactly the take-off speed of a 45° projectile that lands s ahead and h below (erratum G5); CrashSpeed computes 3.6·√g.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects %2 inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the number of samples must be 1 to 100000000, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a choice and cannot be uncertain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a correlation must name two different inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the correlation %1,%2 needs both inputs to be normal (MEAN~SD)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the correlation %1,%2 = %3 must lie strictly between −1 and 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a percentile must be 0 to 100, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the correlation matrix is not positive definite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = &quot;%2&quot; is not a number: write a number such as 0.6 or 1e3%3, or a range LO..HI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = &quot;%2&quot; is not one of the choices: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The throw angles θ1 and θp, for which the row prints no unit, are entered in degrees, like the angles of rows 3, 4 and 7.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 1 – field tests [4], Searle method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_C0 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_C0 max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>brake off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 2 – real collisions [12], Searle method with known flying distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ max marked * in the paper: v_C0 max from eq. (30) with μ min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 6 – PC-Crash simulations, Searle method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 7 – PC-Crash simulations, known impact-to-ground distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_C0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 8 – PC-Crash simulations, Searle method with known flying distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>erratum B13: the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of sp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of s0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of variation of μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) eq. (23), as transcribed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batista (2008) §3.2, eqs. (38)–(40)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“the above relation is reduced to a quadratic equation”: both roots of (39) implied valid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(38) equates (36) with (21), whose closed form squares v_x+ of eq. (12): a root with v_x+ &lt; 0 (the pedestrian would stop at landing) is extraneous and rejected, for (39), the quartic (45) and (43) alike. At Fig. 7&apos;s data the other root tanθ = 3.396 (73.59°, vc0 65.64 km/h) gives sP = 11.90 m through Fig. 2&apos;s analysis, not 16 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>negative: not a friction coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zero: not a friction coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the geometry: s1 + p·h = %1 m ≤ 0 (eq. (36))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the geometry: s1·tanθ + h = %1 m ≤ 0 (eq. (36))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the geometry: 1 − p·tanθ = %1 ≤ 0 (eq. (36))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the geometry: 1 + μ·tanθ = %1 ≤ 0 (eq. (21))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the model: p + μ = %1 ≤ 0, the pedestrian would not come to rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the model: sP − s0 − μ·h = %1 m ≤ 0 (eq. (21))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>extraneous: the pedestrian would stop at landing, v_x+ = %1 km/h &lt; 0 (erratum B17)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>extraneous: its forward analysis (Fig. 2) gives s0 + s1 = %1 m and sP = %2 m (erratum B17)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used by the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>root of (39)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>physical: given as the other root (θ alt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eq. (39) has two physical roots (each gives back s0 + s1 and sP): the results use the flatter launch θ = %1°; the steeper one (θ = %2°) is given as the other root (θ alt, output theta_alt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: the pedestrian would stop at landing (v_x+ = %3 km/h &lt; 0, erratum B17)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: it does not give back s0 + s1 and sP (erratum B17)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is outside the geometry of eqs. (36) and (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle (flatter physical root)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle of the other physical root (none when that root is extraneous)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A root tanθ of (39) is a solution only when s1·tanθ + h &gt; 0, 1 − p·tanθ &gt; 0, 1 + μ·tanθ &gt; 0 and the pedestrian still slides at landing (v_x+ ≥ 0 in eq. (12)): its forward analysis (Fig. 2) then gives back s0 + s1 and sP. Eq. (38) squares v_x+, so a root with v_x+ &lt; 0 is extraneous (erratum B17).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At Fig. 7&apos;s data the root tanθ = 0.2873 (θ = 16.03°) is used; the other root, tanθ = 3.396 (73.59°), is extraneous: thrown at that angle the pedestrian would stop at landing, 11.90 m from the first contact instead of 16 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>real root of the quartic (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>physical, not used: μ_min is the smallest physical root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>root of (43), horizontal launch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>physical, not used: the results take the smaller physical root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The quartic (45) has no physical root for s_ground = %1 m and sp = %2 m: no positive friction coefficient gives them back through the forward analysis of Fig. 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is undefined: eq. (43) has no physical root for these inputs (a positive μ that gives back s0 + s1 and sP with θ = 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The quartic is solved for all its real roots; μ_min is the smallest positive root that is a solution, as the paper&apos;s Newton iteration from 0.5 finds for Fig. 8 (roots −2.1725, −0.6802, 0.4278, 1.5602).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A root μ of the quartic (with tanθ = μ) or of (43) (with θ = 0) is a solution only when its forward analysis (Fig. 2) gives back s0 + s1 and sP: the pedestrian must still slide at landing (v_x+ ≥ 0 in eq. (12)), since (38) squares v_x+ (erratum B17). At Fig. 8&apos;s data the larger root of (43), μ = 11.93, is extraneous.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2..%3 is not a valid range: its lower end %2 exceeds its upper end %3; write the lower end first, %3..%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a sliding adhesion coefficient of 0 a sliding car would never stop, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; a correction factor of 0 would mean that no wheel brakes, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a friction coefficient of 0 a sliding body would not come to rest (on an uphill grade it would stop only for an instant and slide back), so the distance to its rest position gives no speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a rolling resistance coefficient of 0 the car would roll on after landing without stopping, so the distance to its rest position gives no speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; η is the ratio of the pedestrian&apos;s launch speed to the common post-impact speed (eq. (4), about 1): at 0 the pedestrian would not be thrown and eq. (24) divides by η, and the model is not meant for η below 0.2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of car 1 at the instant of the accident, positive in car 1&apos;s direction of travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of car 2 at the instant of the accident, positive in car 2&apos;s own direction of travel, towards car 1 (opposite to car 1&apos;s direction)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Directions: v1 is measured in car 1&apos;s direction of travel and v2 in car 2&apos;s own direction, towards car 1 (the cars meet head-on): a positive v2 means that car 2 was moving towards car 1. In a frame along car 1&apos;s direction of travel, car 2&apos;s velocity is −v2 (e.g. v2 = +17.0 km/h is −4.7 m/s there).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rolling resistance coefficient of the struck car (measured, or from Table B.5, 7.5.4); 0: no rolling resistance, its roll after the impact takes no energy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a triangular distribution needs min ≤ mode ≤ max and min &lt; max, not %2, %3, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a normal distribution needs a finite mean and a positive standard deviation, not %2~%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the normal distribution %2~%3 lies almost entirely outside the valid range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the normal distributions together lie almost entirely outside the valid ranges: almost no sample falls inside all of them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle in radians</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the percentage as a fraction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road angle, p = tan α</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cosine of the road angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sine of the road angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal velocity at the ground impact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical velocity at the ground impact (negative: downwards)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal velocity after the ground impact (negative: the pedestrian stops at landing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total throw distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimum launch speed, at tan θ = μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum launch speed, at θ = 0 (or θ = θ*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(s1 + p·h)², the left-hand factor of the compatibility equation (38)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>root of the quadratic (39) in tan θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1·tan θ + h, must be &gt; 0: the geometry of (36)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 − p·tan θ, must be &gt; 0: the geometry of (36)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 + μ·tan θ, must be &gt; 0: the geometry of (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch speed for this root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle of this root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p + μ, must be &gt; 0: the pedestrian comes to rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP − s0 − μh, must be &gt; 0: the domain of (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 − p·μ, must be &gt; 0: the geometry of (36) at tan θ = μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle of this root, tan θ = μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4(p + μ)(sP − s0 − μh), the right-hand factor of (38)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient A of the quadratic (39) in tan θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient B of the quadratic (39) in tan θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient C of the quadratic (39) in tan θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the admissible root of (39) with the smaller tan θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>smallest positive root of the quartic (45)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>next positive root of (45): the smallest of the deflated polynomial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coefficient of (45) with the rejected roots divided out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum vehicle impact speed in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>discriminant of (43)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cosine of the launch angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sine of the launch angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vehicle impact speed in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>common post-impact speed of vehicle and pedestrian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pedestrian launch speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tangent of the launch angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the vehicle (the pedestrian&apos;s launch speed) √(2g)·μp·(√(h + x/μp) − √h) in m/s, computed as √(2g)·x/(√(h + x/μp) + √h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent reading: row 9&apos;s formula with f, √(2g)·f·(√(h + x/f) − √h) (erratum G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>printed reading: √(2gf(√(h + x/f) − √h)) exactly as printed, for comparison (erratum G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed of the car √(2g)·f·(√(h + x/f) − √h) in m/s (erratum G2), computed as √(2g)·x/(√(h + x/f) + √h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the printed formula √(2gf(√(h + x/f) − √h)) before × 3.6, computed as √(2gx/(√(h + x/f) + √h)); its units are m^0.75/s, not a speed (erratum G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the rider landed in front of the struck car: his mass moves with the motorcycle, 1 + m1/(m2 + mp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the rider passed over the struck car&apos;s roof: 1 + m1/m2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>consistent reading: the rider&apos;s throw speed is row 9&apos;s formula √(2g)·μp·(√(h + sp/μp) − √h) (erratum G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>printed reading: the rider term √(2gμp)·(√(h + sp/μp) − √h) exactly as printed, for comparison (erratum G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>throw speed of the rider √(2g)·μp·(√(h + sp/μp) − √h) (row 9&apos;s formula, erratum G1), computed as √(2g)·sp/(√(h + sp/μp) + √h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rider term as printed √(2gμp)·(√(h + sp/μp) − √h) (erratum G1), computed as √(2g)·sp/(√(μp·h + sp) + √(μp·h))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. A.1 selected: x1 = y10/y11 × (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. A.2 selected: x1 = (x10 + x11)/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>car 2 keeps its own direction after the impact: the “−” sign of note 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>car 2 moves with car 1 in car 1&apos;s direction after the impact: the “+” sign of note 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The standard prints v = √(2gf(√(h + x/f) − √h)) × 3.6, whose units are not a speed; CrashSpeed uses √(2g)·f·(√(h + x/f) − √h) × 3.6, row 9&apos;s formula with f (erratum G2). The reading “as printed” reproduces the printed formula, for comparison only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rider term is the rider&apos;s throw speed of row 9, √(2g)·μp·(√(h + sp/μp) − √h); the standard prints √(2gμp) in place of √(2g)·μp (erratum G1). The reading “as printed” reproduces the printed formula, for comparison only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes its value from %2 of calculation %3, which has no value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1: %2 is not a numeric input and cannot be linked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1: %2 is linked to calculation %3, which is not another calculation of this case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1: %2 is linked to an output that calculation %3 does not have</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1: %2 is in %3 but %4 of calculation %5 is in %6; a link joins quantities of the same unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the links of calculation %1 form a cycle: a calculation cannot take its input from its own result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade in percent: positive uphill, negative downhill (7.5.6; the sign rule of Table A.1 row 13)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment %1: φ%1·k%1 + i/100 = %2 × %3 + (%4)/100 = %5 ≤ 0, so the vehicle does not decelerate on this downhill grade (a%1 = g·(φ%1·k%1 + i/100) ≤ 0); on a braked segment (s%1 &gt; 0) φ%1·k%1 + i/100 must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deceleration on the segment, g·(φk + i/100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deceleration the segment would have; not used: its length is 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>braking time on the segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>braking time on the segment, from v = v0 + at</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SEGMENT 1 (where braking starts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SEGMENT 2 (unused while s2 = 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SEGMENT 3 (last; unused while s3 = 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of segment 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of the braked segment, from the tyre marks (7.5.3); 0: the segment is not used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed before braking over up to three braked segments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v0 = 3.6·√((v_end/3.6)² + 2·Σ aj·sj), aj = g·(φj·kj + i/100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the end of braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the end of the last braked segment: 0 when the vehicle stopped, else e.g. the speed at the instant of the accident</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of segment 1, where braking starts, from the tyre marks (7.5.3); must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of segment 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length of segment 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the start of braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the end of segment 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the end of segment 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>braking time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment 1 is where braking starts, segment 3 the last before the speed v_end; each segment j decelerates at aj = g·(φj·kj + i/100) (5.2.2 with the grade) over its length sj, and v² − v0² = 2as′ (5.2.1) gives the speed at its start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A segment of length 0 is not braked: its φ and k are not used (segments 2 and 3 have length 0 by default). The speed at the end of segment 2 is then v_end when segment 3 is not used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction. On a braked segment φk + i/100 must be &gt; 0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The braking time is Σ (v_start − v_end)j / aj, from v = v0 + at on each segment (5.2.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ·k + i/100 = %1 × %2 + (%3)/100 = %4 ≤ 0, so the vehicle does not decelerate on this downhill grade (a = g·(φ·k + i/100) ≤ 0); to brake from v0 to v &lt; v0, φ·k + i/100 must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v = %1 km/h exceeds v0 = %2 km/h: braking only slows the vehicle; v must be ≤ v0 (0 for a stop)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a = %1 m/s² ≤ 0: on this downhill grade the vehicle could not brake at all; the results hold only because v = v0 asks for no braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed before braking in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed after braking in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reaction, braking and stopping: time and distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a = g·(φk + i/100), t_b = (v0 − v)/a, s_b = (v0² − v²)/(2a), s_r = v0·t_r, s = s_r + s_b</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed before braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the onset of the reaction, e.g. the speed limit or the speed at the start of braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed after braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed at the end of braking: 0 for a stop; must be ≤ v0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sliding adhesion coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reaction time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time from the perception of the danger to the onset of braking, travelled at the constant speed v0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>braking distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reaction distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total time (reaction and braking)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopping distance (reaction and braking)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First the reaction time t_r at the constant speed v0 (s_r = v0·t_r), then braking at the deceleration a = g·(φk + i/100) (5.2.2 with the grade) from v0 to v: t_b = (v0 − v)/a and s_b = (v0² − v²)/(2a) (5.2.1 with a taken as a deceleration, a &gt; 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With v = 0 (a stop), s is the stopping distance from v0, e.g. at the speed limit, to compare with the distance to the point of impact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1 takes its inputs through a chain of %2 calculations; at most %3 can be chained</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the chain has %1 ranged inputs; at most %2 can be searched jointly (give some of them as single values)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the chain of calculations could not be run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui</name>
    <message>
        <source>Table %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>about %1</source>
        <extracomment>Prefix of an approximate table value (the standard prints 约).</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table %1: %2: %3</source>
        <extracomment>Basis of a coefficient: %1 table id, %2 row and column, %3 the value or range.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Erratum %1, %2: printed %3; used: %4</source>
        <extracomment>An erratum of a reference: %1 erratum id, %2 where, %3 what is printed, %4 what is used.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>modified from %1</source>
        <extracomment>The basis of a value taken from an Annex B cell and then changed: %1 the cell (&quot;GB/T 33195-2016 Table B.1: …&quot;).</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::About</name>
    <message>
        <source>version %1 (git commit %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;CrashSpeed&lt;/h3&gt;&lt;p&gt;Reconstruction of vehicle speeds in road traffic accidents.&lt;/p&gt;&lt;p&gt;%1&lt;br&gt;Qt %2&lt;/p&gt;&lt;p&gt;&lt;b&gt;References&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;M. Batista, &lt;i&gt;A Simple Throw Model for Frontal Vehicle-Pedestrian Collisions&lt;/i&gt;, 2008 (Safety and Security in Traffic): the throw model and its five spreadsheets (Figs. 2, 3, 6, 7, 8), with the errata %3 applied.&lt;/li&gt;&lt;li&gt;GB/T 33195-2016 &lt;i&gt;道路交通事故车辆速度鉴定&lt;/i&gt; (Identification for the speed of vehicle involved in road traffic accident): Annex A Table A.1 (14 typical accident forms) and Annex B Tables B.1–B.5, with the errata %4 applied.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Results are computed by the CrashSpeed core; every number shown can be reproduced with &lt;tt&gt;crashspeed-cli eval&lt;/tt&gt;.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexPanel</name>
    <message>
        <source>GB/T 33195-2016 Annex B (informative)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexPicker</name>
    <message>
        <source>GB/T 33195-2016 Annex B — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Choose the cell that fits the scene for %2; the input takes its range, and the cell is recorded as the value&apos;s basis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Use this value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexTableView</name>
    <message>
        <source>Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::BasisDialog</name>
    <message>
        <source>&amp;Note on the measurement (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Basis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Basis of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Not given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Text (a document, a record, a reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Annex B: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Annex B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where does this value come from? The basis is saved with the case and printed in the report.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseDocument</name>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no file name given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add %1 to the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove calculation %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open calculation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename calculation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the case information</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make %1 a range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make %1 a single value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 from Annex B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the basis of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset the inputs of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calculation %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create a recovery file in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the uncertainty set-up of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop the uncertainty set-up of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the uncertainty set-up of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (read-only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was opened read-only, because another CrashSpeed has it open; save the case under another name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is open in another CrashSpeed (process %2 on %3); save the case under another name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 from calculation %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unlink %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseFileController</name>
    <message>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case “%1” has changes that are not saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save them before you go on?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Don&apos;t Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New case.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed cases (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case file cannot be opened.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case is open. Please note:

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is open in another CrashSpeed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It is held by %1 (process %2 on %3). If you both save it, one of you loses the other&apos;s changes.

Open it read-only to look at it, or open it anyway if that CrashSpeed is no longer in use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this computer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Read-Only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” was changed on the disk since you opened or last saved it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another program, or CrashSpeed on another computer or in another window, wrote it. Saving now replaces their changes with yours.

Save yours under another name, reload the file (your unsaved changes are then lost), or overwrite it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Overwrite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Case As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed cases (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reloaded %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case could not be saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any file already there is unchanged. Your changes are still here, and in the recovery file %1 until they are saved; save them somewhere else with File ▸ Save As.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any file already there is unchanged. Your changes are still here, but NOT in a recovery file (it cannot be written either): save them somewhere else with File ▸ Save As now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1. Invalid fields kept their last valid value: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case: %1
File: %2
Calculations: %3
Autosaved: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no case number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recovery file cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore Unsaved Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed did not close normally last time. A case with unsaved changes was kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete It</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Not Now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case was restored; save it to keep it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case has no calculations yet. Add the current panel&apos;s values with Case ▸ Add to Case.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Making the report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report was cancelled; nothing was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be written.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Report written to %1 (%n page(s)).</source>
        <translation type="unfinished">
            <numerusform>Report written to %1 (%n page).</numerusform>
            <numerusform>Report written to %1 (%n pages).</numerusform>
        </translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The CSV file could not be written; any file already there is unchanged.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case&apos;s results were copied to the clipboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be printed.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Report sent to the printer (%n page(s)).</source>
        <translation type="unfinished">
            <numerusform>Report sent to the printer (%n page).</numerusform>
            <numerusform>Report sent to the printer (%n pages).</numerusform>
        </translation>
    </message>
    <message>
        <source>OpenDocument text, for a word processor (*.odt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Inputs without a basis (the report prints &quot;not given&quot;):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the field holds text that is no value; the report uses the last valid value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculations that are not current:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The opinion is the draft from the results; Case Information changes or confirms it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before the report is made, look at these:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Go On</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go &amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseInfoDialog</name>
    <message>
        <source>Case &amp;number:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Commissioning party:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of &amp;acceptance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Institution:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Examiners:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case &amp;summary:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Examination &amp;materials:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Vehicle technical data:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Damage:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Opinion:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No&amp;tes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This text is longer than %1 characters, the most a case file takes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A case holds at most %1 attachments.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is larger than %2 MiB, the most an attachment may have.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scene diagram must be a PNG or JPEG image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An attachment must be a PNG or JPEG image or a UTF-8 text file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road traffic accident scene diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the Scene Diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add an Attachment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images and texts (*.png *.jpg *.jpeg *.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scene diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>supplementary survey data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No attachment. Add the road traffic accident scene diagram here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case Information</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Facts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attach&amp;ments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificate number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Scene &amp;Diagram…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add &amp;Other…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be attached: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drafted from the results: the report prints this draft, following the results, until you change or confirm it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirmed: the case keeps this opinion as written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Changed: the case keeps this opinion as written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Con&amp;firm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the drafted opinion as written, whatever the results become</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseLinks</name>
    <message>
        <source>Calculation %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>= %1 of calculation %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follows %1 of calculation %2, with its band; “Unlink” to type a value instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes %2 from calculation %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseView</name>
    <message>
        <source>no result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no case number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open in its panel: edits of the panel change this calculation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show this calculation in its form&apos;s panel, where its edits go</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the current panel&apos;s values as a new calculation of the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>La&amp;bel and Notes…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case &amp;Information…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case number, commissioning party, examiners, summary, damage, the scene diagram…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation and main result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calculations yet. “Add to Case” in a form&apos;s panel stores its values here; the case file saves them with their bases.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not current: an input is invalid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculations of the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A&amp;dd Current Panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Takes %1 from %2 of calculation %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CdfChart</name>
    <message>
        <source>Cumulative distribution (no run yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cumulative distribution of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples at or below (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cumulative share (from the histogram)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>percentiles (from the samples)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ChartTabs</name>
    <message>
        <source>Result against input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grade factor (Fig. 4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Launch angle factor (Fig. 5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uncertainty</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::DerivationView</name>
    <message>
        <source>Copy Derivation as LaTeX</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Derivation as Text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy every step of this calculation as LaTeX (an align* environment)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy every step of this calculation as plain text</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ErrataDemos</name>
    <message>
        <source>as printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper prints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (the defaults of “%2”): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 2&apos;s data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1 with “+” (eq. (10) as printed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1 with “−” (as eq. (8) gives)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s1 in Fig. 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vy in Fig. 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vy = v0 sinθ − g cosα t1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vy in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_x+ = vx + μ·vy with this vy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_x+ = vx + μ·vy with Fig. 2&apos;s vy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_x+ in Fig. 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP with g = 9.81 m/s² (the spreadsheets)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP with g = 9.8 m/s² (§2.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP in Fig. 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 7&apos;s data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tanθ, the root of (39) used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected (38): right side / left side at that θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>printed (38): right side / left side at that θ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 8&apos;s data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a%1 of the quartic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its smallest positive root μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vc0 max, eq. (30) with the quartic&apos;s μ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the same in m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 8&apos;s row labelled a launch speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. 3&apos;s data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ, eq. (55) as printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ, eq. (55) corrected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ = (μ/v_P0)·∂v_P0/∂μ, central difference of eq. (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f_μ in Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c_v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vc0 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vc0 max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c_v in Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vc0 min in Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vc0 max in Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c_v = √Σ(f_k c_k)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with the trailing “/ f” (f = v_P0 in m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0, eq. (23) as transcribed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_P0, eq. (21)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v0 in Fig. 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, every printed value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>largest |computed − printed| with the caption as printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>largest |computed − printed| with CrashSpeed&apos;s parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, row %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 in Table 8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the defaults of “%1”: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1, printed reading √(2gμp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v1, consistent reading √(2g)·μp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v2, printed reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v2, consistent reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>printed / consistent rider term = 1/√μp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v, printed reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v, consistent reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v, printed reading, computed in cm and converted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v, consistent reading, computed in cm and converted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>g = 9.8 m/s², the standard&apos;s value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3.6·√g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the constant of row 14</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_x+ after landing at that root, eq. (12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP from Fig. 2&apos;s analysis at that root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tanθ, the other root of (39) (a solution, as the paper implies)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_x+ after landing at the other root: the pedestrian would stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP from Fig. 2&apos;s analysis at the other root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sP in Fig. 7</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ErrataView</name>
    <message>
        <source>Printed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied in: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computed now by CrashSpeed&apos;s core for %1:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errata of the references</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every correction CrashSpeed applies to Batista (2008) and to GB/T 33195-2016, with the printed and the applied formula. The numbers are computed now, by the same functions the forms use: red is what the printed formula gives, green what CrashSpeed uses, blue an independent check, grey what the paper prints.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FactorChart</name>
    <message>
        <source>current case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current %1 = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grade factor %1(μ, p), eq. (26), Batista (2008) Fig. 4</source>
        <extracomment>%1 is the symbol u_α with its subscript.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road grade %1 (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Launch angle factor %1(μ, θ), eq. (28), Batista (2008) Fig. 5</source>
        <extracomment>%1 is the symbol u_θ with its subscript.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch angle %1 (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>critical angle %1 = %2°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>critical angle %1 (none for μ ≥ 1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormModel</name>
    <message>
        <source>%1 is empty: enter a number, allowed %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: “%2” has more than one separator. Write one decimal separator (“.” or “,”) and no thousands separators.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2 is outside the allowed range %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the range is inverted; the minimum %2 must not exceed the maximum %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results are not current: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: “%2” is not a number. Allowed: %3; the decimal separator may be “.” or “,”; a range is written LO..HI, LO~HI or LO–HI.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the range “%2” lacks an end: write both, as LO..HI, LO~HI or LO–HI (allowed %3).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormPanel</name>
    <message>
        <source>Results are current, with bands over the ranges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results are current.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Formula:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>INPUT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not in the case: these values are not saved until you add them to the case.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add as New Calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add to Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store these values as another calculation of the case, and edit that one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store these values as a calculation of the case</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormulaView</name>
    <message>
        <source>Copy as LaTeX</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy as text</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::Help</name>
    <message>
        <source>Table %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Symbol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allowed values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Formulas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For the default inputs (a choice of another option takes its own branch, as the formula in words below says):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errata applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening and starting a case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Entering inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ranges of values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bases from Annex B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uncertainty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The speed identification report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exports and copies</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Annex B tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teaching and verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pedestrian throw (Batista 2008)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1: typical accident forms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How to work a case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read from the program&apos;s own commands: what the menus show is what the keys do.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::HelpWindow</name>
    <message>
        <source>CrashSpeed User Guide — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contents of the user guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User guide page</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::HistogramChart</name>
    <message>
        <source>%1th</source>
        <extracomment>An ordinal percentile, e.g. &quot;5th&quot; or &quot;97.5th&quot; percentile.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histogram (no run yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histogram of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>share of the samples (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1st</source>
        <extracomment>An ordinal percentile ending in 1 (not 11), e.g. &quot;1st&quot; or &quot;91st&quot; percentile.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1nd</source>
        <extracomment>An ordinal percentile ending in 2 (not 12), e.g. &quot;2nd&quot; percentile.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1rd</source>
        <extracomment>An ordinal percentile ending in 3 (not 13), e.g. &quot;3rd&quot; percentile.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::InputRow</name>
    <message>
        <source>Allowed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference values: GB/T 33195-2016 Table %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter id: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Basis: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, minimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Basis of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record where the value of %1 comes from: a text, a measurement, or the Annex B cell (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter %1 as a range (minimum and maximum); the results then show their band (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 from Table %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose %1 from GB/T 33195-2016 Table %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Take from Calculation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 from an output of another calculation of the case (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the current value of %1 as a typed value (its band as a range)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 from a calculation or unlink it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::LinkDialog</name>
    <message>
        <source>Take from Calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outputs %1 may take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No other calculation of the case gives an output in %1 that %2 may take (an output of another unit, or of a calculation that takes inputs from this one, would not do).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes the value and band of the output chosen, and follows it when it changes:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the current panel as a PNG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit CrashSpeed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the inputs, results, bands and warnings of this panel as text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset &amp;Inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set every input of this panel back to its default value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Navigator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the list of forms and tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the keyboard focus to the navigator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ne&amp;xt Form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the next form or table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the previous form or table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Larger text, fields and charts (for a projector)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smaller text, fields and charts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Actual Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset the presentation zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Full Screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the whole screen (for a projector)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About CrashSpeed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Presentation zoom: Ctrl+Plus, Ctrl+Minus, Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results not current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results copied to the clipboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Panel Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About CrashSpeed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a new, empty case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open Case…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a case file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the case under another name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the inputs and results of every calculation as CSV (Excel, WPS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Print Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the speed identification report of the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add to Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the current panel&apos;s values as a new calculation of the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open Calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the calculation selected in the case view in its panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Label and Notes…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The label and notes of the selected calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove Calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected calculation from the case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case &amp;Information…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case number, commissioning party, examiners, facts and the scene diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy Case Results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the results of every calculation of the case as text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Case View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the case&apos;s calculations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Panel &amp;Image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last edit (values, ranges, choices, bases, the case)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo the last undone edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add to Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed — %1[*] — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrashSpeed — %1[*]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation %1 of the case: your edits here change it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation %1 of the case, “%2”: your edits here change it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The case is full: a case holds at most %1 calculations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added as calculation %1 of the case.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. Car A, braking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Label:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Notes (printed in the report):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calculation %1 removed (Edit ▸ Undo brings it back).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The image could not be written; any file already there is unchanged.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the speed identification report of the case as PDF, or as OpenDocument text for a word processor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Re&amp;sults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Go to Navigator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Previous Form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The user guide, at the page of the current form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every command that has a key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove Calculation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other calculations take inputs from calculation %1:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove it? Those inputs then keep their current values (or bands) as typed values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keep</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::MessageView</name>
    <message>
        <source>Part of the ranges has no physical solution (%1 of %2 sampled points); the band covers the rest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values are at the midpoint of each range; the band is the smallest and largest value over all the ranges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Basis of the coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errata of the reference applied here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values are at the midpoint of each range, this calculation&apos;s and those of the calculations it takes inputs from; the band is the smallest and largest value over all of them.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::Navigator</name>
    <message>
        <source>Pedestrian throw (Batista 2008)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Annex B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forms and tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GB/T 33195-2016 (Table A.1, 5.2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ResultView</name>
    <message>
        <source>RESULTS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>band (min – max)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output id: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bar spans the band of %1 over the ranged inputs; the line marks the nominal value.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band of %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ResultsText</name>
    <message>
        <source>Inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Basis of the coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SolutionsView</name>
    <message>
        <source>Solutions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used by the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>other root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No physical solution for these inputs: no root gives back the measured distances.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the roots is a physical solution.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SweepCanvas</name>
    <message>
        <source>Result against an input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>band of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>range of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 against %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results are not current</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SweepChart</name>
    <message>
        <source>&amp;Against:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plot:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The input swept along the horizontal axis; the other inputs keep their values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The result drawn on the vertical axis.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TeachingEntries</name>
    <message>
        <source>Teaching and verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper verification (Batista 2008 Tables 1, 2, 6–8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errata of the references</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TornadoChart</name>
    <message>
        <source>Tornado: no uncertain input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effect of each uncertain input on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input at its %1 … %2 percentile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input at its %1 percentile</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TrajectoryChart</name>
    <message>
        <source>Pedestrian throw on the graded road (to scale), Batista (2008) Fig. 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal distance from first contact (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>launch, first ground impact, rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>contact %1 = %2 m</source>
        <extracomment>%1 is the symbol s0 (with its subscript), %2 the distance.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flight %1 = %2 m</source>
        <extracomment>%1 is the symbol s1 (with its subscript), %2 the distance.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide %1 = %2 m</source>
        <extracomment>%1 is the symbol s2 (with its subscript), %2 the distance.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyInputs</name>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixed at the panel&apos;s value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, as typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, from the panel&apos;s value; type to set it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a number: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlation coefficient, strictly between −1 and 1; both inputs must be normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed (panel&apos;s value)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>uniform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>normal, truncated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>triangular</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distribution of %1 in the Monte Carlo run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the panel&apos;s value or range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlations between normal inputs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <extracomment>The accessible name of a distribution parameter field: &quot;mean of v_C0&quot;.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlation coefficient r</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First input of the correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Second input of the correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the panel&apos;s value or range of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follows calculation %1 sample by sample</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyModel</name>
    <message>
        <source>The uncertainty set-up belongs to another form.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct %1 first: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Percentiles: “%1” is not a number; separate the percentiles with spaces or semicolons (a comma is a decimal sign).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Percentiles: %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyView</name>
    <message>
        <source>The values or the set-up changed since this run: run again to update it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running %1 samples…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run did not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled: run again for results.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples, seed %2; %3 without a physical solution.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no sample gave a value.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>standard deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 percentile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples used / without a value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples N:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of Monte Carlo samples (up to %1 here)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same N, seed and set-up give the same digits on every computer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histogram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cumulative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tornado</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keep in the case and report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save this set-up (distributions, N, seed, correlations) with the panel&apos;s calculation in the case file, and print it with its statistics and charts in the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Not taken: the set-up reports %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The percentiles reported for every output, in percent, separated by spaces or semicolons (1 to %1, each 0 to 100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Percentiles (%):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: mean %2, sd %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; median %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; %1 % interval %2 … %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::VerificationChart</name>
    <message>
        <source>Computed against measured or simulated impact speed, Batista (2008) Tables 1, 2, 6, 7, 8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured or simulated impact speed (km/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed = reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>±15 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed %1 (km/h)</source>
        <extracomment>%1 is the symbol v_C0 with its subscript.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::VerificationView</name>
    <message>
        <source>Paper verification: Batista (2008) Tables 1, 2, 6, 7, 8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each row is computed now from its inputs by the same form the panels use, with the corrected captions of the errata. Δ = |computed − printed|; up to %1 it is the printed rounding (green), beyond it the print differs (orange, see the note). Err is the paper&apos;s (reference − mean)/reference. The chart shows the mean of each row&apos;s computed bounds, with a bar from the lower to the upper bound.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Form: %2. Inputs: %3 (errata %4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_C0 %1 (km/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean (km/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Err (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>report</name>
    <message>
        <source>the report&apos;s layout has no page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report would have %1 pages, more than the %2 a report may have</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report&apos;s layout is %1 pixels long, which %2 pages cannot hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>block %1 of the report is laid out outside its %2 pages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>block %1 of the report is not laid out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>block %1 of the report is laid out above the one before it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report&apos;s layout is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the end of the report is laid out on page %1, not on the last (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report was cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report needs a QGuiApplication (fonts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot paint on the output device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot start page %1 of %2 on the output device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot finish painting the report on the output device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: the OpenDocument writer failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
