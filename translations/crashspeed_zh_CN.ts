<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>casefile</name>
    <message>
        <source>undefined</source>
        <translation>未定义</translation>
    </message>
    <message>
        <source>CrashSpeed %1 (%2)</source>
        <translation>CrashSpeed %1（%2）</translation>
    </message>
    <message>
        <source>calculation %1 (%2)</source>
        <translation>计算 %1（%2）</translation>
    </message>
    <message>
        <source>%1: %2 computed results when the case was saved; today it fails: %3</source>
        <translation>%1：保存案件时 %2 得出了结果；现在计算失败：%3</translation>
    </message>
    <message>
        <source>%1: it failed when the case was saved with %2 (%3); today it computes results</source>
        <translation>%1：保存案件时 %2 计算失败（%3）；现在可以得出结果</translation>
    </message>
    <message>
        <source>%1: the recorded output &quot;%2&quot; is no longer computed</source>
        <translation>%1：记录的结果“%2”已不再计算</translation>
    </message>
    <message>
        <source>%1: %2 was %3 with %4, today it is %5</source>
        <translation>%1：%4 计算的 %2 为 %3，现在为 %5</translation>
    </message>
    <message>
        <source>no band</source>
        <translation>无取值区间</translation>
    </message>
    <message>
        <source>%1: the band of %2 was %3 with %4, today it is %5</source>
        <translation>%1：%4 计算的 %2 取值区间为 %3，现在为 %5</translation>
    </message>
    <message>
        <source>%1: the output &quot;%2&quot; was not recorded by %3</source>
        <translation>%1：结果“%2”未由 %3 记录</translation>
    </message>
    <message>
        <source>the file does not exist</source>
        <translation>文件不存在</translation>
    </message>
    <message>
        <source>this is not a regular file</source>
        <translation>不是普通文件</translation>
    </message>
    <message>
        <source>the file is %1 MiB, larger than the %2 MiB a case file may have</source>
        <translation>文件大小为 %1 MiB，超过案件文件允许的 %2 MiB</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>无法读取文件：%1</translation>
    </message>
    <message>
        <source>the case cannot be saved: %1</source>
        <translation>无法保存案件：%1</translation>
    </message>
    <message>
        <source>the case cannot be saved: it would be %1 MiB, larger than the %2 MiB a case file may have (make the attachments smaller)</source>
        <translation>无法保存案件：文件将达 %1 MiB，超过案件文件允许的 %2 MiB（请减小附件）</translation>
    </message>
    <message>
        <source>field &quot;%1&quot;</source>
        <translation>字段 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>found null</source>
        <translation>实际为 null</translation>
    </message>
    <message>
        <source>found %1</source>
        <translation>实际为 %1</translation>
    </message>
    <message>
        <source>found the number %1</source>
        <translation>实际为数值 %1</translation>
    </message>
    <message>
        <source>found the text %1</source>
        <translation>实际为文本 %1</translation>
    </message>
    <message>
        <source>found an array</source>
        <translation>实际为数组</translation>
    </message>
    <message>
        <source>found an object</source>
        <translation>实际为对象</translation>
    </message>
    <message>
        <source>it is missing</source>
        <translation>该项缺失</translation>
    </message>
    <message>
        <source>expected an object {…}, %1</source>
        <translation>应为对象 {…}，%1</translation>
    </message>
    <message>
        <source>expected an array […], %1</source>
        <translation>应为数组 […]，%1</translation>
    </message>
    <message>
        <source>expected at most %1 items, found %2</source>
        <translation>最多允许 %1 项，实际为 %2 项</translation>
    </message>
    <message>
        <source>the text is not valid Unicode</source>
        <translation>文本不是有效的 Unicode</translation>
    </message>
    <message>
        <source>expected at most %1 characters, found %2</source>
        <translation>最多允许 %1 个字符，实际为 %2 个</translation>
    </message>
    <message>
        <source>expected a text &quot;…&quot;, %1</source>
        <translation>应为文本 &quot;…&quot;，%1</translation>
    </message>
    <message>
        <source>expected a number, %1</source>
        <translation>应为数值，%1</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>应为有限数值</translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, found %3</source>
        <translation>应为 %1 至 %2 之间的整数，实际为 %3</translation>
    </message>
    <message>
        <source>unknown field %1 (the fields here are: %2)</source>
        <translation>未知字段 %1（此处的字段为：%2）</translation>
    </message>
    <message>
        <source>the required field &quot;%1&quot; is missing</source>
        <translation>缺少必需字段 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>the required field &quot;kind&quot; is missing</source>
        <translation>缺少必需字段 &quot;kind&quot;</translation>
    </message>
    <message>
        <source>expected &quot;text&quot;, &quot;annex&quot;, &quot;measured&quot; or &quot;none&quot;, found %1</source>
        <translation>应为 &quot;text&quot;、&quot;annex&quot;、&quot;measured&quot; 或 &quot;none&quot;，实际为 %1</translation>
    </message>
    <message>
        <source>basis</source>
        <translation>取值依据</translation>
    </message>
    <message>
        <source>expected at most %1 outputs, found %2</source>
        <translation>最多允许 %1 个结果，实际为 %2 个</translation>
    </message>
    <message>
        <source>output %1</source>
        <translation>结果 %1</translation>
    </message>
    <message>
        <source>expected both &quot;min&quot; and &quot;max&quot;, or neither</source>
        <translation>&quot;min&quot; 与 &quot;max&quot; 应同时给出或同时省略</translation>
    </message>
    <message>
        <source>expected a non-empty error code</source>
        <translation>应为非空的错误代码</translation>
    </message>
    <message>
        <source>unknown form %1 (the forms are: %2)</source>
        <translation>未知的计算形态 %1（可用的形态为：%2）</translation>
    </message>
    <message>
        <source>unknown parameter %1 of form %2 (its parameters are: %3)</source>
        <translation>形态 %2 没有参数 %1（其参数为：%3）</translation>
    </message>
    <message>
        <source>the input &quot;%1&quot; (%2) is missing: a case file gives every input of the form</source>
        <translation>缺少输入“%1”（%2）：案件文件须给出该形态的全部输入</translation>
    </message>
    <message>
        <source>input %1</source>
        <translation>输入 %1</translation>
    </message>
    <message>
        <source>recorded results</source>
        <translation>记录的结果</translation>
    </message>
    <message>
        <source>expected a date YYYY-MM-DD (or &quot;&quot;), found %1</source>
        <translation>应为 YYYY-MM-DD 格式的日期（或 &quot;&quot;），实际为 %1</translation>
    </message>
    <message>
        <source>metadata, examiner %1</source>
        <translation>元数据，鉴定人 %1</translation>
    </message>
    <message>
        <source>expected &quot;scene-diagram&quot;, &quot;supplementary&quot; or &quot;other&quot;, found %1</source>
        <translation>应为 &quot;scene-diagram&quot;、&quot;supplementary&quot; 或 &quot;other&quot;，实际为 %1</translation>
    </message>
    <message>
        <source>the attachment is larger than %1 MiB</source>
        <translation>附件大于 %1 MiB</translation>
    </message>
    <message>
        <source>expected the data in base64 (RFC 4648, standard alphabet, padded, no line breaks)</source>
        <translation>数据应为 base64 编码（RFC 4648 标准字母表，带填充，无换行）</translation>
    </message>
    <message>
        <source>line %1, column %2</source>
        <translation>第 %1 行，第 %2 列</translation>
    </message>
    <message>
        <source>the field %1 is given twice in the same object</source>
        <translation>同一对象中字段 %1 出现了两次</translation>
    </message>
    <message>
        <source>the document is nested more than %1 levels deep</source>
        <translation>文档嵌套超过 %1 层</translation>
    </message>
    <message>
        <source>an object is not closed with } (is the file truncated?)</source>
        <translation>对象未以 } 结束（文件是否被截断？）</translation>
    </message>
    <message>
        <source>expected : after a field name</source>
        <translation>字段名后应为 :</translation>
    </message>
    <message>
        <source>an array is not closed with ] (is the file truncated?)</source>
        <translation>数组未以 ] 结束（文件是否被截断？）</translation>
    </message>
    <message>
        <source>expected , or a closing bracket</source>
        <translation>应为 , 或右括号</translation>
    </message>
    <message>
        <source>expected a value (text, number, true, false, null, object or array)</source>
        <translation>应为一个值（文本、数值、true、false、null、对象或数组）</translation>
    </message>
    <message>
        <source>the file ends inside a number (is it truncated?)</source>
        <translation>文件在数值中间结束（是否被截断？）</translation>
    </message>
    <message>
        <source>not a valid finite number (NaN, Infinity and numbers beyond ±1.8e308 or below 2.2e-308 are not allowed)</source>
        <translation>不是有效的有限数值（不允许 NaN、Infinity 以及绝对值大于 ±1.8e308 或小于 2.2e-308 的数）</translation>
    </message>
    <message>
        <source>invalid escape sequence in a text</source>
        <translation>文本中有无效的转义序列</translation>
    </message>
    <message>
        <source>the text is not valid UTF-8</source>
        <translation>文本不是有效的 UTF-8</translation>
    </message>
    <message>
        <source>a text is not closed with &quot; (is the file truncated?)</source>
        <translation>文本未以 &quot; 结束（文件是否被截断？）</translation>
    </message>
    <message>
        <source>expected an object {…} (is the file empty?)</source>
        <translation>应为对象 {…}（文件是否为空？）</translation>
    </message>
    <message>
        <source>the document is nested too deeply</source>
        <translation>文档嵌套层数过多</translation>
    </message>
    <message>
        <source>the document is too large</source>
        <translation>文档过大</translation>
    </message>
    <message>
        <source>unexpected text after the end of the document</source>
        <translation>文档结束后有多余的文本</translation>
    </message>
    <message>
        <source>not valid JSON</source>
        <translation>不是有效的 JSON</translation>
    </message>
    <message>
        <source>metadata</source>
        <translation>元数据</translation>
    </message>
    <message>
        <source>expected at most %1 examiners, found %2</source>
        <translation>最多允许 %1 名鉴定人，实际为 %2 名</translation>
    </message>
    <message>
        <source>expected the examiner&apos;s name</source>
        <translation>应填写鉴定人姓名</translation>
    </message>
    <message>
        <source>the list of calculations</source>
        <translation>计算列表</translation>
    </message>
    <message>
        <source>expected at most %1 calculations, found %2</source>
        <translation>最多允许 %1 项计算，实际为 %2 项</translation>
    </message>
    <message>
        <source>unknown form %1</source>
        <translation>未知的计算形态 %1</translation>
    </message>
    <message>
        <source>unknown parameter %1 of form %2</source>
        <translation>形态 %2 没有参数 %1</translation>
    </message>
    <message>
        <source>the input is given twice</source>
        <translation>该输入给出了两次</translation>
    </message>
    <message>
        <source>expected a choice {&quot;choice&quot;: …} (one of %1)</source>
        <translation>应为选项 {&quot;choice&quot;: …}（可选：%1）</translation>
    </message>
    <message>
        <source>unknown choice %1 (the choices are: %2)</source>
        <translation>未知选项 %1（可选项为：%2）</translation>
    </message>
    <message>
        <source>expected a number {&quot;value&quot;: n} or a range {&quot;min&quot;: a, &quot;max&quot;: b}, found a choice</source>
        <translation>应为数值 {&quot;value&quot;: n} 或范围 {&quot;min&quot;: a, &quot;max&quot;: b}，实际为选项</translation>
    </message>
    <message>
        <source>expected finite numbers for &quot;min&quot; and &quot;max&quot;</source>
        <translation>&quot;min&quot; 与 &quot;max&quot; 应为有限数值</translation>
    </message>
    <message>
        <source>expected min ≤ max, found min %1 &gt; max %2</source>
        <translation>应满足 min ≤ max，实际 min %1 &gt; max %2</translation>
    </message>
    <message>
        <source>expected the basis as text (use kind &quot;none&quot; for no basis)</source>
        <translation>取值依据应为文本（无依据时用 kind &quot;none&quot;）</translation>
    </message>
    <message>
        <source>unknown Annex B table %1 (the tables are B.1 to B.5)</source>
        <translation>未知的附录 B 表 %1（可用的表为 B.1 至 B.5）</translation>
    </message>
    <message>
        <source>table %1 has rows 0 to %2, found %3</source>
        <translation>表 %1 的行号为 0 至 %2，实际为 %3</translation>
    </message>
    <message>
        <source>table %1 has columns 0 to %2, found %3</source>
        <translation>表 %1 的列号为 0 至 %2，实际为 %3</translation>
    </message>
    <message>
        <source>table %1 has no value in row %2, column %3</source>
        <translation>表 %1 第 %2 行第 %3 列没有数值</translation>
    </message>
    <message>
        <source>the list of attachments</source>
        <translation>附件列表</translation>
    </message>
    <message>
        <source>expected at most %1 attachments, found %2</source>
        <translation>最多允许 %1 个附件，实际为 %2 个</translation>
    </message>
    <message>
        <source>attachment %1 (%2)</source>
        <translation>附件 %1（%2）</translation>
    </message>
    <message>
        <source>the attachment is empty</source>
        <translation>附件为空</translation>
    </message>
    <message>
        <source>the data is not a PNG image</source>
        <translation>数据不是 PNG 图像</translation>
    </message>
    <message>
        <source>the data is not a JPEG image</source>
        <translation>数据不是 JPEG 图像</translation>
    </message>
    <message>
        <source>expected &quot;image/png&quot;, &quot;image/jpeg&quot; or &quot;text/plain&quot;, found %1</source>
        <translation>应为 &quot;image/png&quot;、&quot;image/jpeg&quot; 或 &quot;text/plain&quot;，实际为 %1</translation>
    </message>
    <message>
        <source>a scene diagram must be a PNG or JPEG image</source>
        <translation>道路交通事故现场图必须为 PNG 或 JPEG 图像</translation>
    </message>
    <message>
        <source>the file is larger than %1 MiB</source>
        <translation>文件大于 %1 MiB</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>文件为空</translation>
    </message>
    <message>
        <source>not a valid JSON document: %1</source>
        <translation>不是有效的 JSON 文档：%1</translation>
    </message>
    <message>
        <source>expected a CrashSpeed case file (a JSON object with &quot;format&quot;: &quot;%1&quot;)</source>
        <translation>应为 CrashSpeed 案件文件（含 &quot;format&quot;: &quot;%1&quot; 的 JSON 对象）</translation>
    </message>
    <message>
        <source>this is not a CrashSpeed case file: expected &quot;format&quot;: &quot;%1&quot;, %2</source>
        <translation>不是 CrashSpeed 案件文件：应为 &quot;format&quot;: &quot;%1&quot;，%2</translation>
    </message>
    <message>
        <source>the required field &quot;version&quot; is missing</source>
        <translation>缺少必需字段 &quot;version&quot;</translation>
    </message>
    <message>
        <source> (written by CrashSpeed %1)</source>
        <translation>（由 CrashSpeed %1 写入）</translation>
    </message>
    <message>
        <source>this case file has format version %1%2; this CrashSpeed %3 reads format version %4 and older. Open it with a newer CrashSpeed; it has not been changed</source>
        <translation>此案件文件的格式版本为 %1%2；本 CrashSpeed %3 可读取格式版本 %4 及更早版本。请用更新版本的 CrashSpeed 打开；文件未被修改</translation>
    </message>
    <message>
        <source>written_by</source>
        <translation>写入信息（written_by）</translation>
    </message>
    <message>
        <source>expected a date and time YYYY-MM-DDTHH:MM:SSZ, found %1</source>
        <translation>应为 YYYY-MM-DDTHH:MM:SSZ 格式的日期时间，实际为 %1</translation>
    </message>
    <message>
        <source>recovery</source>
        <translation>恢复信息（recovery）</translation>
    </message>
    <message>
        <source>calculation %1</source>
        <translation>计算 %1</translation>
    </message>
    <message>
        <source>attachment %1</source>
        <translation>附件 %1</translation>
    </message>
    <message>
        <source>calculation %1 (%2), input %3: the value %4 lies outside the Annex B cell it cites (%5)</source>
        <translation>计算 %1（%2），输入 %3：取值 %4 超出其所引用的附录 B 单元格（%5）</translation>
    </message>
    <message>
        <source>expected at most %1 inputs, found %2</source>
        <translation>最多应有 %1 个参数，实有 %2 个</translation>
    </message>
    <message>
        <source>the required field &quot;distribution&quot; is missing</source>
        <translation>缺少必需字段 &quot;distribution&quot;</translation>
    </message>
    <message>
        <source>expected &quot;uniform&quot;, &quot;normal&quot; or &quot;triangular&quot; (an input that is not listed is fixed), found %1</source>
        <translation>应为 &quot;uniform&quot;、&quot;normal&quot; 或 &quot;triangular&quot;（未列出的参数取固定值），实为 %1</translation>
    </message>
    <message>
        <source>%1, correlation %2</source>
        <translation>%1，相关系数 %2</translation>
    </message>
    <message>
        <source>uncertainty set-up</source>
        <translation>不确定度设置</translation>
    </message>
    <message>
        <source>an uncertainty set-up needs format version 2 (this file says version %1)</source>
        <translation>不确定度设置需要格式版本 2（本文件为版本 %1）</translation>
    </message>
    <message>
        <source>expected 1 to %1 percentiles, found %2</source>
        <translation>应有 1 至 %1 个百分位数，实有 %2 个</translation>
    </message>
    <message>
        <source>a choice cannot be uncertain</source>
        <translation>选项类参数不能设为不确定</translation>
    </message>
    <message>
        <source>this form does not use the input</source>
        <translation>本计算模型不使用该参数</translation>
    </message>
    <message>
        <source>the inputs are given twice or out of the form&apos;s order</source>
        <translation>参数重复或未按计算模型的顺序给出</translation>
    </message>
    <message>
        <source>expected finite numbers</source>
        <translation>应为有限数值</translation>
    </message>
    <message>
        <source>a fixed input is not listed (it keeps its value)</source>
        <translation>固定取值的参数不列出（其取原值）</translation>
    </message>
    <message>
        <source>expected at most %1 correlations, found %2</source>
        <translation>最多应有 %1 个相关系数，实有 %2 个</translation>
    </message>
    <message>
        <source>%1 is not a normal input of the set-up: only normal inputs can be correlated</source>
        <translation>%1 不是设置中的正态分布参数：只有正态分布参数可以相关</translation>
    </message>
    <message>
        <source>an input cannot be correlated with itself</source>
        <translation>参数不能与自身相关</translation>
    </message>
    <message>
        <source>expected a correlation strictly between −1 and 1, found %1</source>
        <translation>相关系数应严格介于 −1 与 1 之间，实为 %1</translation>
    </message>
    <message>
        <source>the pair %1, %2 is given twice</source>
        <translation>参数对 %1、%2 重复给出</translation>
    </message>
    <message>
        <source>expected a file name of 1 to %1 characters without / or \, control or bidirectional characters</source>
        <translation>应为 1 至 %1 个字符的文件名，不含 / 或 \、控制字符或双向控制字符</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>it is a folder</source>
        <translation>这是一个文件夹</translation>
    </message>
    <message>
        <source>it is not a regular file (a device or a pipe), and CrashSpeed replaces only regular files</source>
        <translation>这不是普通文件（设备或管道），CrashSpeed 只替换普通文件</translation>
    </message>
    <message>
        <source>the folder %1 does not exist</source>
        <translation>文件夹 %1 不存在</translation>
    </message>
    <message>
        <source>no temporary file could be created beside it</source>
        <translation>无法在其旁边创建临时文件</translation>
    </message>
    <message>
        <source>the file was not open</source>
        <translation>文件未打开</translation>
    </message>
    <message>
        <source>the file on the disk has %1 bytes, not the %2 written</source>
        <translation>磁盘上的文件为 %1 字节，而不是写入的 %2 字节</translation>
    </message>
    <message>
        <source>expected {&quot;value&quot;: n}, {&quot;min&quot;: a, &quot;max&quot;: b}, {&quot;choice&quot;: &quot;id&quot;} or {&quot;link&quot;: …}; none of them is given</source>
        <translation>应为 {&quot;value&quot;: n}、{&quot;min&quot;: a, &quot;max&quot;: b}、{&quot;choice&quot;: &quot;id&quot;} 或 {&quot;link&quot;: …} 之一；均未给出</translation>
    </message>
    <message>
        <source>expected only one of &quot;value&quot;, &quot;min&quot;/&quot;max&quot;, &quot;choice&quot; and &quot;link&quot;</source>
        <translation>&quot;value&quot;、&quot;min&quot;/&quot;max&quot;、&quot;choice&quot; 与 &quot;link&quot; 只能给出其一</translation>
    </message>
    <message>
        <source>link</source>
        <translation>引用</translation>
    </message>
    <message>
        <source>a linked input needs format version 3 (this file says version %1)</source>
        <translation>引用其他计算结果的输入参数需要格式版本 3（本文件为版本 %1）</translation>
    </message>
    <message>
        <source>expected a calculation of this case, 1 to %1, found %2</source>
        <translation>应为本案件中的计算 1 至 %1，实际为 %2</translation>
    </message>
    <message>
        <source>calculation %1 (%2) has no output %3 (its outputs are: %4)</source>
        <translation>计算 %1（%2）没有输出量 %3（其输出量为：%4）</translation>
    </message>
    <message>
        <source>no unit</source>
        <translation>无单位</translation>
    </message>
    <message>
        <source>%1 of calculation %2 is in %3 but the input is in %4; a link joins quantities of the same unit</source>
        <translation>计算 %2 的 %1 单位为 %3，而该输入参数单位为 %4；只能引用单位相同的量</translation>
    </message>
    <message>
        <source>a linked input cannot be uncertain: each sample takes the upstream calculation&apos;s output</source>
        <translation>引用其他计算结果的输入参数不能设为不确定量：每个样本都取上游计算的输出值</translation>
    </message>
    <message>
        <source>takes its inputs through a chain of %1 calculations; at most %2 can be chained</source>
        <translation>经由 %1 个计算组成的链取得输入参数；最多只能串联 %2 个计算</translation>
    </message>
</context>
<context>
    <name>core</name>
    <message>
        <source>%1 expects %2 inputs, got %3</source>
        <translation>%1 需要 %2 个输入，实际为 %3 个</translation>
    </message>
    <message>
        <source>%1 is a choice and cannot be a range</source>
        <translation>%1 为选项，不能取范围</translation>
    </message>
    <message>
        <source>Part of the input ranges has no physical solution (%1 of %2 points searched): the bands cover only the part that has one</source>
        <translation>部分输入范围无物理解（已搜索 %2 个点，其中 %1 个无解）：取值区间只涵盖有解的部分</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (10)</source>
        <translation>Batista (2008) 式 (10)</translation>
    </message>
    <message>
        <source>s1 = v0 cosθ t1 + g sinα t1²/2</source>
        <translation>s1 = v0 cosθ t1 + g sinα t1²/2</translation>
    </message>
    <message>
        <source>s1 = v0 cosθ t1 − g sinα t1²/2, as eq. (8) gives; Fig. 2&apos;s s1 = 9.90 m needs the minus sign</source>
        <translation>s1 = v0 cosθ t1 − g sinα t1²/2，与式 (8) 一致；图 2 的 s1 = 9.90 m 需取减号</translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 2, vy</source>
        <translation>Batista (2008) 图 2，vy</translation>
    </message>
    <message>
        <source>vy = 10.78 km/h</source>
        <translation>vy = 10.78 km/h</translation>
    </message>
    <message>
        <source>vy = v0 sinθ − g cosα t1 = −19.79 km/h (−5.498 m/s), which Fig. 2&apos;s own vxp = 7.39 m/s needs</source>
        <translation>vy = v0 sinθ − g cosα t1 = −19.79 km/h（−5.498 m/s），图 2 自身的 vxp = 7.39 m/s 需要此值</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (38)</source>
        <translation>Batista (2008) 式 (38)</translation>
    </message>
    <message>
        <source>(s1 p + h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(1+p²)(sP − s0 − μh)</source>
        <translation>(s1 p + h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(1+p²)(sP − s0 − μh)</translation>
    </message>
    <message>
        <source>(s1 + p h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(sP − s0 − μh), from equating eqs. (36) and (23)</source>
        <translation>(s1 + p h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(sP − s0 − μh)，由式 (36) 与式 (23) 联立得出</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (42)</source>
        <translation>Batista (2008) 式 (42)</translation>
    </message>
    <message>
        <source>B_θ contains a stray factor h</source>
        <translation>B_θ 中多出一个因子 h</translation>
    </message>
    <message>
        <source>the coefficients are derived from the corrected eq. (38); eq. (43) follows from it at θ = 0</source>
        <translation>各系数由修正后的式 (38) 导出；式 (43) 为其在 θ = 0 时的结果</translation>
    </message>
    <message>
        <source>Batista (2008) eqs. (45)–(46)</source>
        <translation>Batista (2008) 式 (45)–(46)</translation>
    </message>
    <message>
        <source>coefficients of the quartic partly garbled</source>
        <translation>四次方程的系数部分有误</translation>
    </message>
    <message>
        <source>the quartic is the corrected eq. (38) with tanθ = μ, expanded (Fig. 8: a0..a4 = 96.432, 83.379, −340.03, −99.674, 95.12)</source>
        <translation>四次方程为修正后的式 (38) 代入 tanθ = μ 后展开所得（图 8：a0..a4 = 96.432, 83.379, −340.03, −99.674, 95.12）</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (55)</source>
        <translation>Batista (2008) 式 (55)</translation>
    </message>
    <message>
        <source>f_μ = {μ[sP−s0−(2μ+p)h] − [(2μ+p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)]</source>
        <translation>f_μ = {μ[sP−s0−(2μ+p)h] − [(2μ+p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)]</translation>
    </message>
    <message>
        <source>f_μ = μ{[sP−s0−(2μ+p)h] − [(μ+2p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)], which equals the finite-difference derivative of eq. (21)</source>
        <translation>f_μ = μ{[sP−s0−(2μ+p)h] − [(μ+2p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)]，与式 (21) 的有限差分导数相等</translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 3</source>
        <translation>Batista (2008) 图 3</translation>
    </message>
    <message>
        <source>f_μ = 0.213, COV out 0.065, vc0 min/max 46.77 / 53.22 km/h</source>
        <translation>f_μ = 0.213，输出变异系数 0.065，vc0 最小/最大 46.77 / 53.22 km/h</translation>
    </message>
    <message>
        <source>f_μ = 0.272, c_v = 0.0667, vc0 min/max 46.66 / 53.33 km/h (consequence of B6)</source>
        <translation>f_μ = 0.272，c_v = 0.0667，vc0 最小/最大 46.66 / 53.33 km/h（勘误 B6 的结果）</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (49)</source>
        <translation>Batista (2008) 式 (49)</translation>
    </message>
    <message>
        <source>c_v = sqrt(Σ (f_k c_k)²) / f</source>
        <translation>c_v = sqrt(Σ (f_k c_k)²) / f</translation>
    </message>
    <message>
        <source>c_v = sqrt(Σ (f_k c_k)²): the sensitivity coefficients f_k are already relative</source>
        <translation>c_v = sqrt(Σ (f_k c_k)²)：灵敏系数 f_k 已是相对值</translation>
    </message>
    <message>
        <source>Batista (2008) Table 1 caption</source>
        <translation>Batista (2008) 表 1 标题</translation>
    </message>
    <message>
        <source>s0 = 2 m, η = 0.95, h = 1.1 m</source>
        <translation>s0 = 2 m，η = 0.95，h = 1.1 m</translation>
    </message>
    <message>
        <source>the table is reproduced by s0 = 1 m, η = 1.0, h = 1.0 m (μ = 0.6, p = 0, mc = 1542 kg, mp = 80 kg)</source>
        <translation>取 s0 = 1 m、η = 1.0、h = 1.0 m（μ = 0.6，p = 0，mc = 1542 kg，mp = 80 kg）可复现该表</translation>
    </message>
    <message>
        <source>Batista (2008) Table 2 caption</source>
        <translation>Batista (2008) 表 2 标题</translation>
    </message>
    <message>
        <source>mc = 1500 kg</source>
        <translation>mc = 1500 kg</translation>
    </message>
    <message>
        <source>the table is reproduced by mc = 1460 kg, mp = 80 kg, η = 1.0, h = 1 m, s0 = 1 m, p = 0</source>
        <translation>取 mc = 1460 kg、mp = 80 kg、η = 1.0、h = 1 m、s0 = 1 m、p = 0 可复现该表</translation>
    </message>
    <message>
        <source>Batista (2008) Table 6</source>
        <translation>Batista (2008) 表 6</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>reproduced exactly as captioned</source>
        <translation>按标题所列参数可完全复现</translation>
    </message>
    <message>
        <source>Batista (2008) Table 7 caption</source>
        <translation>Batista (2008) 表 7 标题</translation>
    </message>
    <message>
        <source>h = 1.1 m</source>
        <translation>h = 1.1 m</translation>
    </message>
    <message>
        <source>the table is reproduced with h = 1.0 m</source>
        <translation>取 h = 1.0 m 可复现该表</translation>
    </message>
    <message>
        <source>Batista (2008) Table 8 row 1</source>
        <translation>Batista (2008) 表 8 第 1 行</translation>
    </message>
    <message>
        <source>μ = 0.37, 22.95 / 24.48 km/h</source>
        <translation>μ = 0.37，22.95 / 24.48 km/h</translation>
    </message>
    <message>
        <source>the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h</source>
        <translation>四次方程的最小正根为 μ = 0.359，得 22.68 / 24.10 km/h</translation>
    </message>
    <message>
        <source>Batista (2008) Fig. 8 labels</source>
        <translation>Batista (2008) 图 8 标注</translation>
    </message>
    <message>
        <source>“vc0 max 13.61 m/s, 48.99 km/h” labelled as a launch speed</source>
        <translation>“vc0 max 13.61 m/s, 48.99 km/h”被标注为抛射速度</translation>
    </message>
    <message>
        <source>that row is the vehicle impact speed maximum vc0_max = 48.99 km/h, from eq. (30) with the quartic&apos;s μ</source>
        <translation>该行为碰撞瞬间车速最大值 vc0_max = 48.99 km/h，由式 (30) 以四次方程所得 μ 计算</translation>
    </message>
    <message>
        <source>Batista (2008) §2.1</source>
        <translation>Batista (2008) §2.1</translation>
    </message>
    <message>
        <source>g = 9.8 m/s²</source>
        <translation>g = 9.8 m/s²</translation>
    </message>
    <message>
        <source>the spreadsheets use g = 9.81 m/s², the default of the throw forms</source>
        <translation>计算表采用 g = 9.81 m/s²，即抛射模型各形态的默认值</translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)] / [(1 + μ tanθ)√(1 + p²)]</source>
        <translation>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)] / [(1 + μ tanθ)√(1 + p²)]</translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)/√(1 + p²)] / (1 + μ tanθ), which equals eq. (21) since sinα + μ cosα = (p + μ)/√(1 + p²); Fig. 3&apos;s v0 = 11.85 m/s needs it (the printed form gives 11.83 m/s)</source>
        <translation>v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)/√(1 + p²)] / (1 + μ tanθ)，因 sinα + μ cosα = (p + μ)/√(1 + p²)，与式 (21) 相等；图 3 的 v0 = 11.85 m/s 需用此式（按原文公式得 11.83 m/s）</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 6, rider term</source>
        <translation>GB/T 33195-2016 表 A.1 序号 6，骑车人项</translation>
    </message>
    <message>
        <source>m_p·sqrt(2gμ_p)·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h))</source>
        <translation>m_p·sqrt(2gμ_p)·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h))</translation>
    </message>
    <message>
        <source>m_p·sqrt(2g)·μ_p·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h)) (and likewise with sinθ_p): the rider&apos;s throw speed of row 9</source>
        <translation>m_p·sqrt(2g)·μ_p·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h))（含 sinθ_p 的项同理）：即序号 9 的骑车人抛出速度</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 11</source>
        <translation>GB/T 33195-2016 表 A.1 序号 11</translation>
    </message>
    <message>
        <source>v = sqrt(2gf(sqrt(h + x/f) − sqrt(h))) × 3.6</source>
        <translation>v = sqrt(2gf(sqrt(h + x/f) − sqrt(h))) × 3.6</translation>
    </message>
    <message>
        <source>v = sqrt(2g)·f·(sqrt(h + x/f) − sqrt(h)) × 3.6: as printed the units do not come out as a speed</source>
        <translation>v = sqrt(2g)·f·(sqrt(h + x/f) − sqrt(h)) × 3.6：原文公式所得结果的单位不是速度单位</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 rows 3, 4, 7</source>
        <translation>GB/T 33195-2016 表 A.1 序号 3、4、7</translation>
    </message>
    <message>
        <source>angles “单位为度 (rad)”</source>
        <translation>角度的单位标注“单位为度 (rad)”</translation>
    </message>
    <message>
        <source>angles are entered in degrees</source>
        <translation>角度按度输入</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 7</source>
        <translation>GB/T 33195-2016 表 A.1 序号 7</translation>
    </message>
    <message>
        <source>v1 = sqrt(2gφks)·sinθ</source>
        <translation>v1 = sqrt(2gφks)·sinθ</translation>
    </message>
    <message>
        <source>used as printed; it ignores the masses, so it is a lower bound for the two-wheeler</source>
        <translation>按原文公式使用；该式未考虑质量，所得为二轮车车速的下限</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 14 note</source>
        <translation>GB/T 33195-2016 表 A.1 序号 14 注</translation>
    </message>
    <message>
        <source>“experimental formula”</source>
        <translation>“实验得到的经验公式”</translation>
    </message>
    <message>
        <source>11.27 = 3.6·sqrt(9.8): the exact formula of a 45° projectile</source>
        <translation>11.27 = 3.6·sqrt(9.8)：即 45° 抛射的精确公式</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1 row 5 note</source>
        <translation>GB/T 33195-2016 表 A.1 序号 5 注</translation>
    </message>
    <message>
        <source>valid for motorcycles of 90–219 kg</source>
        <translation>适用于质量在 90–219 kg 的摩托车</translation>
    </message>
    <message>
        <source>outside that range the result is given with a warning</source>
        <translation>超出该范围时给出结果并附警告</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 5.1.2.2</source>
        <translation>GB/T 33195-2016 5.1.2.2</translation>
    </message>
    <message>
        <source>ω′ “千米每小时（rad/s）”</source>
        <translation>ω′“千米每小时（rad/s）”</translation>
    </message>
    <message>
        <source>弧度每秒 (rad/s); no formula is affected</source>
        <translation>弧度每秒（rad/s）；不影响任何公式</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table B.1 header</source>
        <translation>GB/T 33195-2016 表 B.1 表头</translation>
    </message>
    <message>
        <source>garbled header</source>
        <translation>表头错乱</translation>
    </message>
    <message>
        <source>surface × {dry, wet} × {below 48 km/h, above 48 km/h}</source>
        <translation>路面状况 × {干燥, 潮湿} × {48 km/h 以下, 48 km/h 以上}</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table B.3</source>
        <translation>GB/T 33195-2016 表 B.3</translation>
    </message>
    <message>
        <source>“丰田” (Toyota) motorcycle models</source>
        <translation>“丰田”摩托车型号</translation>
    </message>
    <message>
        <source>shown as printed; the source probably means another maker, as Toyota makes no motorcycles</source>
        <translation>按原文列出；丰田不生产摩托车，原文所指应为其他厂家</translation>
    </message>
    <message>
        <source>%1 = %2 is not a finite number</source>
        <translation>%1 = %2 不是有限数值</translation>
    </message>
    <message>
        <source>%1: choice number %2 does not exist</source>
        <translation>%1：选项编号 %2 不存在</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3</translation>
    </message>
    <message>
        <source>too many inputs</source>
        <translation>输入过多</translation>
    </message>
    <message>
        <source>%1 has no finite value for these inputs</source>
        <translation>对这些输入，%1 没有有限值</translation>
    </message>
    <message>
        <source>%1 is undefined for these inputs</source>
        <translation>对这些输入，%1 无定义</translation>
    </message>
    <message>
        <source>CONSTANTS</source>
        <translation>常量</translation>
    </message>
    <message>
        <source>INPUT</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>OUTPUT</source>
        <translation>输出</translation>
    </message>
    <message>
        <source>SENSITIVITY</source>
        <translation>灵敏系数</translation>
    </message>
    <message>
        <source>COEFFICIENTS OF VARIATION</source>
        <translation>变异系数</translation>
    </message>
    <message>
        <source>acceleration of gravity</source>
        <translation>重力加速度</translation>
    </message>
    <message>
        <source>gravitational acceleration; the paper&apos;s spreadsheets use 9.81 (erratum B15)</source>
        <translation>重力加速度；该文献的计算表取 9.81（勘误 B15）</translation>
    </message>
    <message>
        <source>mass of vehicle</source>
        <translation>车辆质量</translation>
    </message>
    <message>
        <source>mass of the striking vehicle</source>
        <translation>碰撞车辆的质量</translation>
    </message>
    <message>
        <source>mass of pedestrian</source>
        <translation>行人质量</translation>
    </message>
    <message>
        <source>mass of the pedestrian</source>
        <translation>行人的质量</translation>
    </message>
    <message>
        <source>initial speed of vehicle</source>
        <translation>碰撞瞬间车速</translation>
    </message>
    <message>
        <source>vehicle impact speed</source>
        <translation>碰撞瞬间车速（道路交通事故瞬间车辆速度）</translation>
    </message>
    <message>
        <source>car-pedestrian launch factor</source>
        <translation>行人碰撞系数</translation>
    </message>
    <message>
        <source>pedestrian impact factor: launch speed over the common post-impact speed</source>
        <translation>行人碰撞系数：行人抛射速度与碰撞后共同速度之比</translation>
    </message>
    <message>
        <source>contact time</source>
        <translation>接触时间</translation>
    </message>
    <message>
        <source>time the pedestrian stays in contact with the vehicle</source>
        <translation>行人与车辆保持接触的时间</translation>
    </message>
    <message>
        <source>contact distance</source>
        <translation>接触距离</translation>
    </message>
    <message>
        <source>distance travelled while in contact with the vehicle</source>
        <translation>与车辆接触期间行人移动的距离</translation>
    </message>
    <message>
        <source>height of pedestrian COG at launch</source>
        <translation>抛射时人体质心高度</translation>
    </message>
    <message>
        <source>launch height of the pedestrian&apos;s centre of gravity</source>
        <translation>抛射时行人人体质心的高度</translation>
    </message>
    <message>
        <source>angle of launch relative to x axis</source>
        <translation>抛射角（相对 x 轴）</translation>
    </message>
    <message>
        <source>pedestrian launch angle, measured from the road surface</source>
        <translation>行人抛射角，自路面起量</translation>
    </message>
    <message>
        <source>road grade = tan α</source>
        <translation>道路坡度 = tan α</translation>
    </message>
    <message>
        <source>road grade, positive uphill in the direction of travel</source>
        <translation>道路坡度，沿行驶方向上坡为正</translation>
    </message>
    <message>
        <source>coefficient of friction over sliding distance</source>
        <translation>人体与地面的摩擦系数</translation>
    </message>
    <message>
        <source>pedestrian-ground friction coefficient (GB/T 33195 Table B.4)</source>
        <translation>人体与地面的摩擦系数（GB/T 33195 表 B.4）</translation>
    </message>
    <message>
        <source>total distance</source>
        <translation>抛距</translation>
    </message>
    <message>
        <source>total throw distance, from first contact to the pedestrian&apos;s rest position</source>
        <translation>总抛距：从首次接触点至行人停止位置的距离</translation>
    </message>
    <message>
        <source>distance to impact with ground</source>
        <translation>碰撞点至第一落地点距离</translation>
    </message>
    <message>
        <source>distance from first contact to the pedestrian&apos;s first ground impact</source>
        <translation>从首次接触点至行人第一落地点的距离</translation>
    </message>
    <message>
        <source>estimated coefficient of variation of this input, used in eq. (49)</source>
        <translation>该输入的变异系数估计值，用于式 (49)</translation>
    </message>
    <message>
        <source>μ = %1 cannot stop the pedestrian on a %2 % grade: μ must exceed −p = %3</source>
        <translation>μ = %1 时行人在 %2 % 的坡道上无法停止：μ 必须大于 −p = %3</translation>
    </message>
    <message>
        <source>sp = %1 m is too short: the throw distance must exceed s0 + μ·h = %2 m</source>
        <translation>sp = %1 m 过短：抛距必须大于 s0 + μ·h = %2 m</translation>
    </message>
    <message>
        <source>The pedestrian stops at landing (eq. (12) gives v_x+ ≤ 0): there is no sliding phase, and the throw model&apos;s sliding assumption does not hold</source>
        <translation>行人落地即停止（式 (12) 得 v_x+ ≤ 0）：没有滑移阶段，抛射模型的滑移假设不成立</translation>
    </message>
    <message>
        <source>The flying distance is negative: the pedestrian lands behind the launch point</source>
        <translation>飞行距离为负：行人落在抛出点后方</translation>
    </message>
    <message>
        <source>common post-impact speed, eq. (3)</source>
        <translation>碰撞后共同速度，式 (3)</translation>
    </message>
    <message>
        <source>pedestrian launch speed, eq. (4)</source>
        <translation>行人抛射速度，式 (4)</translation>
    </message>
    <message>
        <source>flying time, eq. (9)</source>
        <translation>飞行时间，式 (9)</translation>
    </message>
    <message>
        <source>flying distance, eq. (10) with erratum B1</source>
        <translation>飞行距离，式 (10)（按勘误 B1）</translation>
    </message>
    <message>
        <source>horizontal velocity at ground impact, eq. (7)</source>
        <translation>落地时水平速度，式 (7)</translation>
    </message>
    <message>
        <source>vertical velocity at ground impact, eq. (7)</source>
        <translation>落地时竖直速度，式 (7)</translation>
    </message>
    <message>
        <source>horizontal velocity after ground impact, eq. (12)</source>
        <translation>落地后水平速度，式 (12)</translation>
    </message>
    <message>
        <source>sliding time, eq. (17)</source>
        <translation>滑移时间，式 (17)</translation>
    </message>
    <message>
        <source>sliding distance, eq. (18)</source>
        <translation>滑移距离，式 (18)</translation>
    </message>
    <message>
        <source>total throw time, eq. (2)</source>
        <translation>总抛射时间，式 (2)</translation>
    </message>
    <message>
        <source>total throw distance, eq. (1)</source>
        <translation>总抛距，式 (1)</translation>
    </message>
    <message>
        <source>Analysis of pedestrian throw distance</source>
        <translation>行人抛距分析</translation>
    </message>
    <message>
        <source>v_P0 = η·v_C0/(1 + m_P/m_C); t1 = [v_P0 sinθ + √(v_P0² sin²θ + 2gh cosα)]/(g cosα); s1 = v_P0 cosθ·t1 − g sinα·t1²/2; v_x+ = v_x + μ v_y; s2 = (v_x+)²/[2g(sinα + μ cosα)]; s_P = s0 + s1 + s2</source>
        <translation>v_P0 = η·v_C0/(1 + m_P/m_C)；t1 = [v_P0 sinθ + √(v_P0² sin²θ + 2gh cosα)]/(g cosα)；s1 = v_P0 cosθ·t1 − g sinα·t1²/2；v_x+ = v_x + μ v_y；s2 = (v_x+)²/[2g(sinα + μ cosα)]；s_P = s0 + s1 + s2</translation>
    </message>
    <message>
        <source>launch speed of pedestrian</source>
        <translation>行人抛射速度</translation>
    </message>
    <message>
        <source>flying time</source>
        <translation>飞行时间</translation>
    </message>
    <message>
        <source>flying distance</source>
        <translation>飞行距离</translation>
    </message>
    <message>
        <source>impact time</source>
        <translation>碰撞至第一次落地时间</translation>
    </message>
    <message>
        <source>impact distance</source>
        <translation>碰撞点至第一落地点距离</translation>
    </message>
    <message>
        <source>horizontal velocity at impact with ground</source>
        <translation>落地时水平速度</translation>
    </message>
    <message>
        <source>vertical velocity at impact with ground (negative = downwards)</source>
        <translation>落地时竖直速度（负值向下）</translation>
    </message>
    <message>
        <source>initial horizontal velocity after impact with ground</source>
        <translation>落地后初始水平速度</translation>
    </message>
    <message>
        <source>sliding time</source>
        <translation>滑移时间</translation>
    </message>
    <message>
        <source>sliding distance</source>
        <translation>滑移距离</translation>
    </message>
    <message>
        <source>total time</source>
        <translation>总抛射时间</translation>
    </message>
    <message>
        <source>The pedestrian is a mass point launched from height h; air resistance is neglected; the impact with the ground is plastic with Coulomb friction (Batista 2008, §2.1).</source>
        <translation>将行人视为从高度 h 抛出的质点；忽略空气阻力；与地面的碰撞为带库仑摩擦的塑性碰撞（Batista 2008，§2.1）。</translation>
    </message>
    <message>
        <source>Road grade p = tan α, positive uphill.</source>
        <translation>道路坡度 p = tan α，上坡为正。</translation>
    </message>
    <message>
        <source>θ = %1° is too steep downwards: eq. (23) needs 1 + μ·tanθ &gt; 0</source>
        <translation>θ = %1° 向下过陡：式 (23) 要求 1 + μ·tanθ &gt; 0</translation>
    </message>
    <message>
        <source>The coefficient of variation is 1 or more: the lower bound vc0·(1 − c_v) is not meaningful</source>
        <translation>变异系数不小于 1：下限 vc0·(1 − c_v) 没有意义</translation>
    </message>
    <message>
        <source>throw distance less contact and landing terms</source>
        <translation>抛距减去接触项与落地项</translation>
    </message>
    <message>
        <source>pedestrian launch speed, eq. (23)</source>
        <translation>行人抛射速度，式 (23)</translation>
    </message>
    <message>
        <source>vehicle impact speed, eq. (24)</source>
        <translation>碰撞瞬间车速，式 (24)</translation>
    </message>
    <message>
        <source>coefficient of variation, eq. (49) with erratum B8</source>
        <translation>变异系数，式 (49)（按勘误 B8）</translation>
    </message>
    <message>
        <source>Reconstruction from the throw distance</source>
        <translation>由抛距再现碰撞车速</translation>
    </message>
    <message>
        <source>v_P0 = √[2g(p + μ)(1 + tan²θ)(s_P − s0 − μh)/√(1 + p²)] / (1 + μ tanθ) (21, 23; erratum B16); v_C0 = (1 + m_P/m_C)·v_P0/η; c_v = √Σ(f_k c_k)²; v_C0 min/max = v_C0(1 ∓ c_v)</source>
        <translation>v_P0 = √[2g(p + μ)(1 + tan²θ)(s_P − s0 − μh)/√(1 + p²)] / (1 + μ tanθ)（式 (21)、(23)；勘误 B16）；v_C0 = (1 + m_P/m_C)·v_P0/η；c_v = √Σ(f_k c_k)²；v_C0 最小/最大 = v_C0(1 ∓ c_v)</translation>
    </message>
    <message>
        <source>initial speed of vehicle, lower bound vc0·(1 − c_v)</source>
        <translation>碰撞瞬间车速下限 vc0·(1 − c_v)</translation>
    </message>
    <message>
        <source>initial speed of vehicle, upper bound vc0·(1 + c_v)</source>
        <translation>碰撞瞬间车速上限 vc0·(1 + c_v)</translation>
    </message>
    <message>
        <source>coefficient of variation of the result, eq. (49)</source>
        <translation>结果的变异系数，式 (49)</translation>
    </message>
    <message>
        <source>sensitivity to h, eq. (50)</source>
        <translation>对 h 的灵敏系数，式 (50)</translation>
    </message>
    <message>
        <source>sensitivity to sp, eq. (51)</source>
        <translation>对 sp 的灵敏系数，式 (51)</translation>
    </message>
    <message>
        <source>sensitivity to s0, eq. (52)</source>
        <translation>对 s0 的灵敏系数，式 (52)</translation>
    </message>
    <message>
        <source>sensitivity to p, eq. (53)</source>
        <translation>对 p 的灵敏系数，式 (53)</translation>
    </message>
    <message>
        <source>sensitivity to θ, eq. (54)</source>
        <translation>对 θ 的灵敏系数，式 (54)</translation>
    </message>
    <message>
        <source>sensitivity to μ, eq. (55) corrected (erratum B6)</source>
        <translation>对 μ 的灵敏系数，式 (55) 修正式（勘误 B6）</translation>
    </message>
    <message>
        <source>For p = 0 and s0 = 0, eq. (23) is the Searle formula.</source>
        <translation>p = 0 且 s0 = 0 时，式 (23) 即 Searle 公式。</translation>
    </message>
    <message>
        <source>The sensitivity coefficients are relative: f_k = (ξ_k / v_P0)·∂v_P0/∂ξ_k; they hold for v_C0 as well, which is proportional to v_P0.</source>
        <translation>灵敏系数为相对值：f_k = (ξ_k / v_P0)·∂v_P0/∂ξ_k；由于 v_C0 与 v_P0 成正比，这些系数对 v_C0 同样适用。</translation>
    </message>
    <message>
        <source>θ* is undefined for μ ≥ 1 (eq. (29)): u_θ &lt; 1 for every angle, and the maximum is at θ = 0</source>
        <translation>μ ≥ 1 时 θ* 无定义（式 (29)）：对任何抛射角均有 u_θ &lt; 1，最大值在 θ = 0 处</translation>
    </message>
    <message>
        <source>The maximum holds for launch angles up to θ* (eq. (30)); steeper launches could need up to 1/μ times more (eq. (31))</source>
        <translation>该最大值适用于不超过 θ* 的抛射角（式 (30)）；更陡的抛射可能需要最多 1/μ 倍的速度（式 (31)）</translation>
    </message>
    <message>
        <source>launch angle of the minimum, eq. (32)</source>
        <translation>最小值对应的抛射角，式 (32)</translation>
    </message>
    <message>
        <source>minimal angle factor, eq. (33)</source>
        <translation>最小抛射角系数，式 (33)</translation>
    </message>
    <message>
        <source>grade factor, eq. (26)</source>
        <translation>坡度系数，式 (26)</translation>
    </message>
    <message>
        <source>Reconstruction from the throw distance (Searle method)</source>
        <translation>由抛距再现碰撞车速（Searle 法）</translation>
    </message>
    <message>
        <source>v_P0 min = √[2g(μ + p)(s_P − s0 − μh) / ((1 + μ²)√(1 + p²))] (34); v_P0 max = √[2g(μ + p)(s_P − s0 − μh)/√(1 + p²)] (30); θ* = arctan[2μ/(1 − μ²)] (29)</source>
        <translation>v_P0 最小 = √[2g(μ + p)(s_P − s0 − μh) / ((1 + μ²)√(1 + p²))] (34)；v_P0 最大 = √[2g(μ + p)(s_P − s0 − μh)/√(1 + p²)] (30)；θ* = arctan[2μ/(1 − μ²)] (29)</translation>
    </message>
    <message>
        <source>angle of launch of the minimum, tanθ = μ</source>
        <translation>最小值对应的抛射角，tanθ = μ</translation>
    </message>
    <message>
        <source>critical launch angle</source>
        <translation>临界抛射角</translation>
    </message>
    <message>
        <source>launch speed of pedestrian, minimum</source>
        <translation>行人抛射速度最小值</translation>
    </message>
    <message>
        <source>initial speed of vehicle, minimum</source>
        <translation>碰撞瞬间车速最小值</translation>
    </message>
    <message>
        <source>launch speed of pedestrian, maximum</source>
        <translation>行人抛射速度最大值</translation>
    </message>
    <message>
        <source>initial speed of vehicle, maximum</source>
        <translation>碰撞瞬间车速最大值</translation>
    </message>
    <message>
        <source>The Searle method brackets the launch speed over the unknown launch angle: the minimum at tanθ = μ, the maximum at θ = 0 (or θ = θ*).</source>
        <translation>Searle 法按未知的抛射角给出抛射速度的范围：最小值在 tanθ = μ 处，最大值在 θ = 0（或 θ = θ*）处。</translation>
    </message>
    <message>
        <source>s_ground = %1 m must exceed the contact distance s0 = %2 m</source>
        <translation>s_ground = %1 m 必须大于接触距离 s0 = %2 m</translation>
    </message>
    <message>
        <source>sp = %1 m is shorter than the distance to the first ground impact s_ground = %2 m</source>
        <translation>sp = %1 m 小于碰撞点至第一落地点距离 s_ground = %2 m</translation>
    </message>
    <message>
        <source>coefficient A of the quadratic (39) in tanθ</source>
        <translation>关于 tanθ 的二次方程 (39) 的系数 A</translation>
    </message>
    <message>
        <source>coefficient B of the quadratic (39) in tanθ</source>
        <translation>关于 tanθ 的二次方程 (39) 的系数 B</translation>
    </message>
    <message>
        <source>coefficient C of the quadratic (39) in tanθ</source>
        <translation>关于 tanθ 的二次方程 (39) 的系数 C</translation>
    </message>
    <message>
        <source>discriminant B² − 4AC</source>
        <translation>判别式 B² − 4AC</translation>
    </message>
    <message>
        <source>No launch angle reconciles the flying distance %1 m with the throw distance %2 m for μ = %3 (eq. (39) has no admissible root)</source>
        <translation>μ = %3 时，没有抛射角能使飞行距离 %1 m 与抛距 %2 m 相符（式 (39) 无可接受的根）</translation>
    </message>
    <message>
        <source>%1 is undefined: eq. (39) has only one admissible root</source>
        <translation>%1 无定义：式 (39) 只有一个可接受的根</translation>
    </message>
    <message>
        <source>Reconstruction with known flying distance</source>
        <translation>已知飞行距离的碰撞车速再现</translation>
    </message>
    <message>
        <source>A tan²θ + B tanθ + C = 0 (39) from (s1 + p h)²(1 + μ tanθ)² = 4(p + μ)(s1 tanθ + h)(1 − p tanθ)(s_P − s0 − μh) (38, erratum B3); v_P0 = (s1 + p h)√{g(1 + tan²θ)/[2(s1 tanθ + h)(1 − p tanθ)√(1 + p²)]} (36)</source>
        <translation>A tan²θ + B tanθ + C = 0 (39)，由 (s1 + p h)²(1 + μ tanθ)² = 4(p + μ)(s1 tanθ + h)(1 − p tanθ)(s_P − s0 − μh)（式 (38)，勘误 B3）；v_P0 = (s1 + p h)√{g(1 + tan²θ)/[2(s1 tanθ + h)(1 − p tanθ)√(1 + p²)]} (36)</translation>
    </message>
    <message>
        <source>launch speed of pedestrian for the other root</source>
        <translation>另一个根对应的行人抛射速度</translation>
    </message>
    <message>
        <source>initial speed of vehicle for the other root</source>
        <translation>另一个根对应的碰撞瞬间车速</translation>
    </message>
    <message>
        <source>quartic coefficient a0, eq. (45)</source>
        <translation>四次方程系数 a0，式 (45)</translation>
    </message>
    <message>
        <source>quartic coefficient a1, eq. (45)</source>
        <translation>四次方程系数 a1，式 (45)</translation>
    </message>
    <message>
        <source>quartic coefficient a2, eq. (45)</source>
        <translation>四次方程系数 a2，式 (45)</translation>
    </message>
    <message>
        <source>quartic coefficient a3, eq. (45)</source>
        <translation>四次方程系数 a3，式 (45)</translation>
    </message>
    <message>
        <source>quartic coefficient a4, eq. (45)</source>
        <translation>四次方程系数 a4，式 (45)</translation>
    </message>
    <message>
        <source>Eq. (43) gives μ = %1 ≥ 1, an unrealistic friction coefficient: the paper recommends its maximum only when μ &lt; 1</source>
        <translation>式 (43) 得 μ = %1 ≥ 1，该摩擦系数不符合实际：该文献仅建议在 μ &lt; 1 时采用其最大值</translation>
    </message>
    <message>
        <source>Reconstruction with known flying distance (Searle method)</source>
        <translation>已知飞行距离的碰撞车速再现（Searle 法）</translation>
    </message>
    <message>
        <source>μ_min: smallest positive root of a0μ⁴ + a1μ³ + a2μ² + a3μ + a4 = 0, eq. (38) with tanθ = μ (errata B3, B5); v_C0 min from (34) and v_C0 max from (30) with μ_min; μ at θ = 0 from (43)</source>
        <translation>μ_min：a0μ⁴ + a1μ³ + a2μ² + a3μ + a4 = 0 的最小正根，即式 (38) 代入 tanθ = μ（勘误 B3、B5）；v_C0 最小值由式 (34)、v_C0 最大值由式 (30) 以 μ_min 计算；θ = 0 时的 μ 由式 (43) 计算</translation>
    </message>
    <message>
        <source>coefficient of friction over sliding distance (quartic root)</source>
        <translation>人体与地面的摩擦系数（四次方程的根）</translation>
    </message>
    <message>
        <source>launch angle, tanθ = μ</source>
        <translation>抛射角，tanθ = μ</translation>
    </message>
    <message>
        <source>launch speed of pedestrian, minimum (34)</source>
        <translation>行人抛射速度最小值 (34)</translation>
    </message>
    <message>
        <source>initial speed of vehicle, maximum (30) with the quartic&apos;s μ</source>
        <translation>碰撞瞬间车速最大值（式 (30)，取四次方程的 μ）</translation>
    </message>
    <message>
        <source>coefficient of friction for a horizontal launch, eq. (43)</source>
        <translation>水平抛射时的摩擦系数，式 (43)</translation>
    </message>
    <message>
        <source>launch speed of pedestrian, horizontal launch</source>
        <translation>水平抛射时的行人抛射速度</translation>
    </message>
    <message>
        <source>initial speed of vehicle, horizontal launch</source>
        <translation>水平抛射时的碰撞瞬间车速</translation>
    </message>
    <message>
        <source>“θ = μ” in §3.3 of the paper means tanθ = μ.</source>
        <translation>该文献 §3.3 中的“θ = μ”指 tanθ = μ。</translation>
    </message>
    <message>
        <source>gravitational acceleration</source>
        <translation>重力加速度</translation>
    </message>
    <message>
        <source>gravitational acceleration; GB/T 33195 prescribes 9.8 m/s²</source>
        <translation>重力加速度；GB/T 33195 规定取 9.8 m/s²</translation>
    </message>
    <message>
        <source>not used: this row is an empirical formula in km/h that contains no g; the input is kept only for a uniform interface</source>
        <translation>未使用：本序号为以 km/h 表示的经验公式，不含 g；保留此输入仅为界面统一</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the car on the road (measured at the scene, 7.5.1, or from Table B.1)</source>
        <translation>汽车滑动附着系数（现场测定，见 7.5.1，或查表 B.1）</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor: 1 when all wheels brake; 0.5 for a four-wheeled vehicle braking one front and one rear wheel (7.5.2)</source>
        <translation>附着系数修正值：全轮制动时取 1；四轮汽车一前轮和一后轮制动时取 0.5（7.5.2）</translation>
    </message>
    <message>
        <source>slide distance after the impact, from the tyre or scrape marks (7.5.3)</source>
        <translation>碰撞后的滑移距离，由轮胎痕迹或刮擦痕迹确定（7.5.3）</translation>
    </message>
    <message>
        <source>slip deflection angle, in degrees (erratum G3): the angle between the direction of travel before the impact and the line from the centre of mass at impact to the centre of mass at rest (7.5.7)</source>
        <translation>滑移偏向角，单位为度（勘误 G3）：车辆碰撞前的行驶方向与碰撞时车辆质心投影点和停止时车辆质心投影点连线的夹角（7.5.7）</translation>
    </message>
    <message>
        <source>Angles are entered in degrees: the standard&apos;s label “单位为度 (rad)” contradicts itself (erratum G3).</source>
        <translation>角度按度输入：标准中“单位为度 (rad)”的标注自相矛盾（勘误 G3）。</translation>
    </message>
    <message>
        <source>%1 = %2 km/h is negative: the inputs are inconsistent (check the plastic deformation, the slide distances and the direction after the impact)</source>
        <translation>%1 = %2 km/h 为负值：输入相互矛盾（请检查塑性变形量、滑移距离和碰撞后的运动方向）</translation>
    </message>
    <message>
        <source>fall time from the height h</source>
        <translation>从高度 h 落下的时间</translation>
    </message>
    <message>
        <source>flight distance before the first ground contact</source>
        <translation>第一次接触地面前的飞行距离</translation>
    </message>
    <message>
        <source>slide distance on the ground</source>
        <translation>在地面上的滑移距离</translation>
    </message>
    <message>
        <source>x10 = %1 m exceeds x11 = %2 m: the minimum plastic deformation x10 must not exceed the maximum x11</source>
        <translation>x10 = %1 m 大于 x11 = %2 m：塑性变形量最小值 x10 不得大于最大值 x11</translation>
    </message>
    <message>
        <source>y11 = %1 m: with shape a1 (Fig. A.1) x1 = y10/y11 × (x10 + x11)/2 needs a width of the deformed side y11 &gt; 0</source>
        <translation>y11 = %1 m：按形态 a1（图 A.1），x1 = y10/y11 × (x10 + x11)/2 要求车辆被撞变形一侧的宽度 y11 &gt; 0</translation>
    </message>
    <message>
        <source>y11 = %1 m is too small: x1 = y10/y11 × (x10 + x11)/2 has no finite value</source>
        <translation>y11 = %1 m 过小：x1 = y10/y11 × (x10 + x11)/2 没有有限值</translation>
    </message>
    <message>
        <source>y10 = %1 m exceeds the width of the deformed side y11 = %2 m: with Fig. A.1 the deformed length should not exceed the width, and x1 now exceeds the mean deformation</source>
        <translation>y10 = %1 m 大于车辆被撞变形一侧的宽度 y11 = %2 m：按图 A.1，变形长度不应超过该宽度，此时 x1 已大于平均变形量</translation>
    </message>
    <message>
        <source>plastic deformation, Fig. A.1: y10/y11 × (x10 + x11)/2</source>
        <translation>塑性变形量，图 A.1：y10/y11 × (x10 + x11)/2</translation>
    </message>
    <message>
        <source>plastic deformation, Fig. A.2: (x10 + x11)/2</source>
        <translation>塑性变形量，图 A.2：(x10 + x11)/2</translation>
    </message>
    <message>
        <source>effective collision speed of car 1 (empirical, note 1)</source>
        <translation>1 车的有效碰撞速度（经验公式，注 1）</translation>
    </message>
    <message>
        <source>effective collision speed of car 2</source>
        <translation>2 车的有效碰撞速度</translation>
    </message>
    <message>
        <source>post-impact speed of car 1, from its slide</source>
        <translation>1 车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>post-impact speed of car 2, from its slide</source>
        <translation>2 车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>momentum-weighted post-impact speed (sign from note 2)</source>
        <translation>按动量加权的碰撞后速度（符号按注 2）</translation>
    </message>
    <message>
        <source>Car-to-car frontal collision</source>
        <translation>轿车与轿车正面碰撞</translation>
    </message>
    <message>
        <source>v1 = 105.3·x1 + [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; v2 = 105.3·x1·m1/m2 − [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; Fig. A.1: x1 = y10/y11 × (x10 + x11)/2; Fig. A.2: x1 = (x10 + x11)/2</source>
        <translation>v1 = 105.3·x1 + [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6；v2 = 105.3·x1·m1/m2 − [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6；图 A.1：x1 = y10/y11 × (x10 + x11)/2；图 A.2：x1 = (x10 + x11)/2</translation>
    </message>
    <message>
        <source>mass of car 1</source>
        <translation>1 车质量</translation>
    </message>
    <message>
        <source>mass of car 2</source>
        <translation>2 车质量</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of car 1</source>
        <translation>1 车滑动附着系数</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of car 2</source>
        <translation>2 车滑动附着系数</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of car 1</source>
        <translation>1 车附着系数修正值</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of car 2</source>
        <translation>2 车附着系数修正值</translation>
    </message>
    <message>
        <source>slide distance of car 1 after the impact</source>
        <translation>1 车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>slide distance of car 2 after the impact</source>
        <translation>2 车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>minimum plastic deformation</source>
        <translation>车辆塑性变形量最小值</translation>
    </message>
    <message>
        <source>minimum plastic deformation (residual crush) of the deformed front</source>
        <translation>车辆前部变形处的塑性变形量（残余变形）最小值</translation>
    </message>
    <message>
        <source>maximum plastic deformation</source>
        <translation>车辆塑性变形量最大值</translation>
    </message>
    <message>
        <source>maximum plastic deformation (residual crush) of the deformed front</source>
        <translation>车辆前部变形处的塑性变形量（残余变形）最大值</translation>
    </message>
    <message>
        <source>length from the minimum to the maximum deformation</source>
        <translation>车辆塑性变形量最小值处距最大值处长度</translation>
    </message>
    <message>
        <source>length from the point of minimum to the point of maximum plastic deformation; used only with shape a1 (Fig. A.1)</source>
        <translation>塑性变形量最小值处至最大值处的长度；仅用于形态 a1（图 A.1）</translation>
    </message>
    <message>
        <source>width of the deformed side</source>
        <translation>车辆被撞变形一侧的宽度</translation>
    </message>
    <message>
        <source>width of the deformed side of the car; used only with shape a1 (Fig. A.1), where it must be &gt; 0</source>
        <translation>车辆被撞变形一侧的宽度；仅用于形态 a1（图 A.1），此时必须 &gt; 0</translation>
    </message>
    <message>
        <source>deformation shape</source>
        <translation>变形投影形态</translation>
    </message>
    <message>
        <source>shape of the deformation projected on the ground: Fig. A.1 or Fig. A.2 of the standard</source>
        <translation>事故车辆变形在地面上的垂直投影形态：标准的图 A.1 或图 A.2</translation>
    </message>
    <message>
        <source>Fig. A.1: x1 = y10/y11 × (x10 + x11)/2</source>
        <translation>图 A.1：x1 = y10/y11 × (x10 + x11)/2</translation>
    </message>
    <message>
        <source>Fig. A.2: x1 = (x10 + x11)/2</source>
        <translation>图 A.2：x1 = (x10 + x11)/2</translation>
    </message>
    <message>
        <source>motion of car 2 after the impact</source>
        <translation>碰撞后 2 车的运动</translation>
    </message>
    <message>
        <source>note 2 of row 1: “−” when car 2 keeps moving in its own direction, “+” when it is carried along in car 1&apos;s direction</source>
        <translation>序号 1 注 2：碰撞后 2 车沿原有方向运动时取“−”号，碰撞后 2 车随 1 车沿 1 车方向运动时取“+”号</translation>
    </message>
    <message>
        <source>car 2 keeps its own direction (“−” sign)</source>
        <translation>2 车沿原方向运动（“−”号）</translation>
    </message>
    <message>
        <source>car 2 moves with car 1 in car 1&apos;s direction (“+” sign)</source>
        <translation>2 车随 1 车运动（“+”号）</translation>
    </message>
    <message>
        <source>plastic deformation</source>
        <translation>汽车塑性变形量</translation>
    </message>
    <message>
        <source>speed of car 1 at the instant of the accident</source>
        <translation>1 车事故瞬间车速</translation>
    </message>
    <message>
        <source>speed of car 2 at the instant of the accident</source>
        <translation>2 车事故瞬间车速</translation>
    </message>
    <message>
        <source>Note 1: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in frontal collisions (105.3 km/h per metre).</source>
        <translation>注 1：上式中采用了轿车正面碰撞道路交通事故车辆有效碰撞速度和塑性变形量的经验公式（每米 105.3 km/h）。</translation>
    </message>
    <message>
        <source>Note 2: take “−” when car 2 keeps moving in its original direction after the impact, “+” when car 2 moves with car 1 in car 1&apos;s direction.</source>
        <translation>注 2：碰撞后 2 车沿原有方向运动时，取“−”号；碰撞后 2 车随 1 车沿 1 车方向运动时，取“+”号。</translation>
    </message>
    <message>
        <source>A negative speed means that the inputs are inconsistent; it is shown with a warning.</source>
        <translation>速度为负值表示输入相互矛盾；结果照常显示并附警告。</translation>
    </message>
    <message>
        <source>common post-impact speed of the two cars</source>
        <translation>两车碰撞后的共同速度</translation>
    </message>
    <message>
        <source>effective collision speed of the striking car (empirical)</source>
        <translation>碰撞车的有效碰撞速度（经验公式）</translation>
    </message>
    <message>
        <source>effective collision speed of the struck car (empirical)</source>
        <translation>被碰撞车的有效碰撞速度（经验公式）</translation>
    </message>
    <message>
        <source>Car-to-car rear-end collision</source>
        <translation>轿车与轿车追尾碰撞</translation>
    </message>
    <message>
        <source>v1 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 + m2·[2 × 17.9·x2/(m1 + m2) + 4.6/m1]; v2 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 − 2 × 17.9·m1·x2/(m1 + m2) − 4.6</source>
        <translation>v1 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 + m2·[2 × 17.9·x2/(m1 + m2) + 4.6/m1]；v2 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 − 2 × 17.9·m1·x2/(m1 + m2) − 4.6</translation>
    </message>
    <message>
        <source>mass of the striking car</source>
        <translation>碰撞车质量</translation>
    </message>
    <message>
        <source>mass of the struck car</source>
        <translation>被碰撞车质量</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the striking car</source>
        <translation>碰撞车滑动附着系数</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the striking car</source>
        <translation>碰撞车附着系数修正值</translation>
    </message>
    <message>
        <source>slide distance of the striking car after the impact</source>
        <translation>碰撞车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>slide distance of the struck car after the impact</source>
        <translation>被碰撞车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>rolling resistance coefficient of the struck car</source>
        <translation>被碰撞车的滚动阻力系数</translation>
    </message>
    <message>
        <source>plastic deformation of the struck car</source>
        <translation>被碰撞车塑性变形量</translation>
    </message>
    <message>
        <source>plastic deformation (residual crush) of the struck car</source>
        <translation>被碰撞车的塑性变形量（残余变形）</translation>
    </message>
    <message>
        <source>speed of the striking car at the instant of the accident</source>
        <translation>交通事故瞬间碰撞车速度</translation>
    </message>
    <message>
        <source>speed of the struck car at the instant of the accident</source>
        <translation>交通事故瞬间被碰撞车速度</translation>
    </message>
    <message>
        <source>Note: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in rear-end collisions.</source>
        <translation>注：上式中采用了轿车追尾碰撞道路交通事故车辆有效碰撞速度和塑性变形量的经验公式。</translation>
    </message>
    <message>
        <source>A negative v2 means that the inputs are inconsistent; it is shown with a warning.</source>
        <translation>v2 为负值表示输入相互矛盾；结果照常显示并附警告。</translation>
    </message>
    <message>
        <source>post-impact speed of the striking vehicle, from its slide</source>
        <translation>碰撞车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>post-impact speed of the struck vehicle, from its slide</source>
        <translation>被碰撞车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>Vehicle-to-vehicle right-angle side collision</source>
        <translation>汽车与汽车直角侧面碰撞</translation>
    </message>
    <message>
        <source>v1 = [√(2gφ1k1s1)·cosα + (m2/m1)·√(2gφ2k2s2)·sinβ] × 3.6; v2 = [(m1/m2)·√(2φ1gk1s1)·sinα + √(2φ2gk2s2)·cosβ] × 3.6</source>
        <translation>v1 = [√(2gφ1k1s1)·cosα + (m2/m1)·√(2gφ2k2s2)·sinβ] × 3.6；v2 = [(m1/m2)·√(2φ1gk1s1)·sinα + √(2φ2gk2s2)·cosβ] × 3.6</translation>
    </message>
    <message>
        <source>mass of the struck vehicle</source>
        <translation>被碰撞车质量</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the striking vehicle</source>
        <translation>碰撞车滑动附着系数</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the struck vehicle</source>
        <translation>被碰撞车滑动附着系数</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the striking vehicle</source>
        <translation>碰撞车附着系数修正值</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the struck vehicle</source>
        <translation>被碰撞车附着系数修正值</translation>
    </message>
    <message>
        <source>slide distance of the striking vehicle after the impact</source>
        <translation>碰撞车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>slide distance of the struck vehicle after the impact</source>
        <translation>被碰撞车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>slip deflection angle of the striking vehicle</source>
        <translation>碰撞车滑移偏向角</translation>
    </message>
    <message>
        <source>slip deflection angle of the struck vehicle</source>
        <translation>被碰撞车滑移偏向角</translation>
    </message>
    <message>
        <source>speed of the striking vehicle at the instant of the accident</source>
        <translation>交通事故瞬间碰撞车速度</translation>
    </message>
    <message>
        <source>speed of the struck vehicle at the instant of the accident</source>
        <translation>交通事故瞬间被碰撞车速度</translation>
    </message>
    <message>
        <source>post-impact speed of the car, from its slide</source>
        <translation>汽车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>momentum factor, rider over the roof</source>
        <translation>动量系数（骑车人越过车顶）</translation>
    </message>
    <message>
        <source>momentum factor, rider in front of the car</source>
        <translation>动量系数（骑车人落在车前）</translation>
    </message>
    <message>
        <source>Motorcycle strikes car side, car&apos;s lateral motion changed</source>
        <translation>摩托车碰撞汽车侧面且汽车碰撞后侧向运动状态改变</translation>
    </message>
    <message>
        <source>v1 = √(2gφks)·cosθ × 3.6; rider lands in front of the struck car: v2 = [1 + m1/(m2 + mp)]·√(2gφks)·sinθ × 3.6; rider passes over its roof: v2 = (1 + m1/m2)·√(2gφks)·sinθ × 3.6</source>
        <translation>v1 = √(2gφks)·cosθ × 3.6；骑车人落在被碰撞车前时：v2 = [1 + m1/(m2 + mp)]·√(2gφks)·sinθ × 3.6；骑车人越过被碰撞车顶时：v2 = (1 + m1/m2)·√(2gφks)·sinθ × 3.6</translation>
    </message>
    <message>
        <source>mass of the car</source>
        <translation>汽车质量</translation>
    </message>
    <message>
        <source>mass of the motorcycle</source>
        <translation>摩托车质量</translation>
    </message>
    <message>
        <source>mass of the rider</source>
        <translation>骑车人质量</translation>
    </message>
    <message>
        <source>mass of the rider; used only when the rider lands in front of the struck car</source>
        <translation>骑车人质量；仅在骑车人落在被碰撞车前时使用</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient of the car</source>
        <translation>汽车的滑动附着系数</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor</source>
        <translation>附着系数修正值</translation>
    </message>
    <message>
        <source>slide distance of the car after the impact</source>
        <translation>汽车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>slip deflection angle of the struck car</source>
        <translation>被碰撞车滑移偏向角</translation>
    </message>
    <message>
        <source>motion of the rider</source>
        <translation>骑车人的运动</translation>
    </message>
    <message>
        <source>where the rider went: landed in front of the struck car (his mass moves with the motorcycle) or passed over its roof</source>
        <translation>骑车人的去向：落在被碰撞车前（其质量随摩托车运动）或越过被碰撞车顶</translation>
    </message>
    <message>
        <source>rider lands in front of the struck car</source>
        <translation>骑车人落在被碰撞车前</translation>
    </message>
    <message>
        <source>rider passes over the struck car&apos;s roof</source>
        <translation>骑车人越过被碰撞车顶</translation>
    </message>
    <message>
        <source>speed of the car at the instant of the accident</source>
        <translation>交通事故瞬间汽车速度</translation>
    </message>
    <message>
        <source>speed of the motorcycle at the instant of the accident</source>
        <translation>交通事故瞬间摩托车速度</translation>
    </message>
    <message>
        <source>m1 = %1 kg is outside 90–219 kg, the motorcycle masses the empirical formula was derived for (note of row 5, erratum G6): the result is an extrapolation</source>
        <translation>m1 = %1 kg 超出 90–219 kg，即该经验公式所依据的摩托车质量范围（序号 5 注，勘误 G6）：结果为外推值</translation>
    </message>
    <message>
        <source>mass factor</source>
        <translation>质量系数</translation>
    </message>
    <message>
        <source>speed from the wheelbase reduction (empirical)</source>
        <translation>由轴距减少量计算的速度（经验公式）</translation>
    </message>
    <message>
        <source>Motorcycle strikes car side, wheelbase reduced</source>
        <translation>摩托车碰撞轿车侧面且轴距减少</translation>
    </message>
    <message>
        <source>v = (1 + m1/m2)/(1 + m1/1950) × (150D + 12)</source>
        <translation>v = (1 + m1/m2)/(1 + m1/1950) × (150D + 12)</translation>
    </message>
    <message>
        <source>wheelbase reduction</source>
        <translation>摩托车轴距减少量</translation>
    </message>
    <message>
        <source>reduction of the motorcycle&apos;s wheelbase by the impact</source>
        <translation>碰撞造成的摩托车轴距减少量</translation>
    </message>
    <message>
        <source>Note: the formula applies to collisions of motorcycles of 90–219 kg with cars; outside that range the result is given with a warning (erratum G6).</source>
        <translation>注：上式适用于质量在 90–219 kg 的摩托车与轿车的碰撞；超出该范围时给出结果并附警告（勘误 G6）。</translation>
    </message>
    <message>
        <source>Empirical formula in km/h: g has no effect.</source>
        <translation>以 km/h 表示的经验公式：g 不起作用。</translation>
    </message>
    <message>
        <source>Printed reading (erratum G1): the rider term uses √(2gμp) as printed, which does not reduce to the slide speed √(2gμp·sp) for h = 0 and falls as μp rises; it exceeds the consistent reading by the factor 1/√μp = %1. Use it for comparison only.</source>
        <translation>原文公式（勘误 G1）：骑车人项按原文使用 √(2gμp)，当 h = 0 时不能化为滑移速度 √(2gμp·sp)，且随 μp 增大而减小；其值为修正公式的 1/√μp = %1 倍。仅供比较。</translation>
    </message>
    <message>
        <source>post-impact speed of the two-wheeler, from its slide</source>
        <translation>二轮车碰撞后的速度，由其滑移计算</translation>
    </message>
    <message>
        <source>throw speed of the rider, printed reading (erratum G1)</source>
        <translation>骑车人抛出速度，原文公式（勘误 G1）</translation>
    </message>
    <message>
        <source>throw speed of the rider (row 9&apos;s formula, erratum G1)</source>
        <translation>骑车人抛出速度（序号 9 的公式，勘误 G1）</translation>
    </message>
    <message>
        <source>Car strikes a two-wheeler&apos;s side at its centre of mass</source>
        <translation>汽车与二轮摩托车或自行车质心侧面碰撞</translation>
    </message>
    <message>
        <source>v1 = [m1·cosθ1·√(2gμ1s1) + mp·√(2g)·μp·cosθp·(√(h + sp/μp) − √h)]/(m1 + mp) × 3.6; v2 = [m1·sinθ1·√(2gμ1s1) + mp·√(2g)·μp·sinθp·(√(h + sp/μp) − √h) + m2·√(2gφ2k2s2)]/m2 × 3.6</source>
        <translation>v1 = [m1·cosθ1·√(2gμ1s1) + mp·√(2g)·μp·cosθp·(√(h + sp/μp) − √h)]/(m1 + mp) × 3.6；v2 = [m1·sinθ1·√(2gμ1s1) + mp·√(2g)·μp·sinθp·(√(h + sp/μp) − √h) + m2·√(2gφ2k2s2)]/m2 × 3.6</translation>
    </message>
    <message>
        <source>mass of the two-wheeler</source>
        <translation>二轮摩托车或自行车质量</translation>
    </message>
    <message>
        <source>friction coefficient of the two-wheeler&apos;s body on the road</source>
        <translation>二轮摩托车或自行车车体与路面摩擦系数</translation>
    </message>
    <message>
        <source>friction coefficient between the fallen two-wheeler&apos;s body and the road (Table B.2: overturned motorcycle 0.55–0.7)</source>
        <translation>倒地的二轮摩托车或自行车车体与路面的摩擦系数（表 B.2：翻倒摩托车的滑行 0.55–0.7）</translation>
    </message>
    <message>
        <source>slide distance of the two-wheeler after the impact</source>
        <translation>二轮摩托车或自行车碰撞后的滑移距离</translation>
    </message>
    <message>
        <source>throw angle of the two-wheeler</source>
        <translation>二轮摩托车或自行车被抛出的角度</translation>
    </message>
    <message>
        <source>angle at which the two-wheeler is thrown, from its direction of travel, in degrees</source>
        <translation>二轮摩托车或自行车被抛出的角度，自其行驶方向起量，单位为度</translation>
    </message>
    <message>
        <source>friction coefficient between the rider and the ground</source>
        <translation>骑车人与地面的摩擦系数</translation>
    </message>
    <message>
        <source>friction coefficient between the clothed rider and the ground (Table B.4)</source>
        <translation>着装骑车人与地面的摩擦系数（表 B.4）</translation>
    </message>
    <message>
        <source>throw distance of the rider</source>
        <translation>骑车人碰撞后的滑移距离（抛距）</translation>
    </message>
    <message>
        <source>distance the rider travels after the impact, from the impact to his rest position</source>
        <translation>碰撞后骑车人移动的距离，自碰撞点至其停止位置</translation>
    </message>
    <message>
        <source>throw angle of the rider</source>
        <translation>骑车人被抛出的角度</translation>
    </message>
    <message>
        <source>angle at which the rider is thrown, from the two-wheeler&apos;s direction of travel, in degrees</source>
        <translation>骑车人被抛出的角度，自二轮车行驶方向起量，单位为度</translation>
    </message>
    <message>
        <source>centre-of-mass height of the rider</source>
        <translation>碰撞时骑车人的质心高度</translation>
    </message>
    <message>
        <source>height of the rider&apos;s centre of mass at the impact</source>
        <translation>碰撞时骑车人质心的高度</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor of the car</source>
        <translation>汽车附着系数修正值</translation>
    </message>
    <message>
        <source>reading of the rider term</source>
        <translation>骑车人抛出速度项的公式</translation>
    </message>
    <message>
        <source>consistent: the rider&apos;s throw speed of row 9, √(2g)·μp·(…) (erratum G1); printed: √(2gμp)·(…) exactly as printed, for comparison, always with a warning</source>
        <translation>修正公式：采用序号 9 的骑车人抛出速度 √(2g)·μp·(…)（勘误 G1）；原文公式：完全按原文 √(2gμp)·(…)，仅供比较，始终附警告</translation>
    </message>
    <message>
        <source>consistent reading √(2g)·μp (erratum G1)</source>
        <translation>修正公式 √(2g)·μp（勘误 G1）</translation>
    </message>
    <message>
        <source>as printed √(2gμp) (for comparison)</source>
        <translation>原文公式 √(2gμp)（仅供比较）</translation>
    </message>
    <message>
        <source>speed of the two-wheeler at the instant of the accident</source>
        <translation>交通事故瞬间二轮摩托车或自行车速度</translation>
    </message>
    <message>
        <source>v1 ignores the masses (erratum G4): it is a lower bound for the two-wheeler&apos;s speed; momentum conservation gives more unless the masses are equal</source>
        <translation>v1 未考虑质量（勘误 G4）：所得为二轮车车速的下限；除非两者质量相等，按动量守恒计算的结果更大</translation>
    </message>
    <message>
        <source>Car strikes a two-wheeler&apos;s side forward of its centre of mass</source>
        <translation>汽车与二轮摩托车或自行车质心的前侧侧面碰撞</translation>
    </message>
    <message>
        <source>v1 = √(2gφks) × sinθ × 3.6; v2 = √(2gφks) × cosθ × 3.6</source>
        <translation>v1 = √(2gφks) × sinθ × 3.6；v2 = √(2gφks) × cosθ × 3.6</translation>
    </message>
    <message>
        <source>slip deflection angle of the car</source>
        <translation>汽车滑移偏向角</translation>
    </message>
    <message>
        <source>speed of the two-wheeler at the instant of the accident (lower bound)</source>
        <translation>交通事故瞬间二轮摩托车或自行车速度（下限）</translation>
    </message>
    <message>
        <source>v1 does not depend on the masses: it is a lower bound for the two-wheeler&apos;s speed (erratum G4).</source>
        <translation>v1 与质量无关：所得为二轮车车速的下限（勘误 G4）。</translation>
    </message>
    <message>
        <source>Car rear-ends a bicycle</source>
        <translation>汽车与自行车追尾碰撞</translation>
    </message>
    <message>
        <source>v1 = (m2 + m1 + mp)/m1 · √(2gφks1) × 3.6</source>
        <translation>v1 = (m2 + m1 + mp)/m1 · √(2gφks1) × 3.6</translation>
    </message>
    <message>
        <source>mass of the bicycle</source>
        <translation>自行车质量</translation>
    </message>
    <message>
        <source>The momentum balance of the formula treats the bicycle and its rider as at rest before the impact; a bicycle moving ahead in the same direction would give a lower car speed.</source>
        <translation>该公式的动量平衡将自行车及骑车人视为碰撞前静止；若自行车在前方同向行驶，汽车车速应更低。</translation>
    </message>
    <message>
        <source>Vehicle strikes a pedestrian, pedestrian thrown</source>
        <translation>汽车与行人碰撞且行人碰撞后被抛出</translation>
    </message>
    <message>
        <source>v = √(2g) × μp × (√(h + x/μp) − √h) × 3.6</source>
        <translation>v = √(2g) × μp × (√(h + x/μp) − √h) × 3.6</translation>
    </message>
    <message>
        <source>friction coefficient between the body and the ground</source>
        <translation>人体与地面的摩擦系数</translation>
    </message>
    <message>
        <source>friction coefficient between the clothed body and the ground (Table B.4)</source>
        <translation>着装人体与地面的摩擦系数（表 B.4）</translation>
    </message>
    <message>
        <source>throw distance</source>
        <translation>抛距</translation>
    </message>
    <message>
        <source>straight-line distance from the point of contact to the final rest position of the pedestrian&apos;s centre of mass</source>
        <translation>碰撞接触到人体质心最终停留位置的直线距离</translation>
    </message>
    <message>
        <source>centre-of-mass height of the pedestrian</source>
        <translation>行人质心高度</translation>
    </message>
    <message>
        <source>height of the pedestrian&apos;s centre of mass at the impact</source>
        <translation>碰撞时行人质心高度</translation>
    </message>
    <message>
        <source>speed of the vehicle at the instant of the accident</source>
        <translation>交通事故瞬间汽车速度</translation>
    </message>
    <message>
        <source>The formula is that of a body launched horizontally from the height h at the vehicle&apos;s speed that then slides to rest: x = v·√(2h/g) + v²/(2gμp).</source>
        <translation>该公式对应人体以车速自高度 h 水平抛出、落地后滑移至停止的运动：x = v·√(2h/g) + v²/(2gμp)。</translation>
    </message>
    <message>
        <source>L = %1 m is too small: r = C²/(8L) + L/2 has no finite value</source>
        <translation>L = %1 m 过小：r = C²/(8L) + L/2 没有有限值</translation>
    </message>
    <message>
        <source>h = %1 m is too small: v = √(g·r·d/(2h)) × 3.6 has no finite value</source>
        <translation>h = %1 m 过小：v = √(g·r·d/(2h)) × 3.6 没有有限值</translation>
    </message>
    <message>
        <source>Critical rollover speed of a rigid vehicle: valid only if the tyres do not slide sideways first, i.e. if the sliding adhesion coefficient φ ≥ d/(2h) = %1; with a smaller φ the vehicle slides before it reaches this speed</source>
        <translation>刚性车辆的侧翻临界速度：仅当轮胎不先发生侧滑时成立，即滑动附着系数 φ ≥ d/(2h) = %1；φ 较小时，车辆在达到该速度之前即发生侧滑</translation>
    </message>
    <message>
        <source>L = %1 m exceeds half the chord C/2 = %2 m: the arc would be more than a semicircle; check the chord and the chord height</source>
        <translation>L = %1 m 大于半弦长 C/2 = %2 m：圆弧将超过半圆；请检查弦长和弦高</translation>
    </message>
    <message>
        <source>turning radius (radius of the arc mark)</source>
        <translation>转弯半径（地面弧形痕迹半径）</translation>
    </message>
    <message>
        <source>rollover threshold: lateral acceleration in units of g, and the least φ for rollover before sliding</source>
        <translation>侧翻阈值：以 g 为单位的侧向加速度，也是侧翻先于侧滑所需的最小 φ</translation>
    </message>
    <message>
        <source>Critical rollover speed on a level road</source>
        <translation>汽车在水平路面侧翻的临界速度</translation>
    </message>
    <message>
        <source>v = √(g·r·d/(2h)) × 3.6, r = C²/(8L) + L/2</source>
        <translation>v = √(g·r·d/(2h)) × 3.6，r = C²/(8L) + L/2</translation>
    </message>
    <message>
        <source>chord length</source>
        <translation>弦长</translation>
    </message>
    <message>
        <source>length of a chord of the arc tyre mark</source>
        <translation>地面弧形轮胎痕迹的弦长</translation>
    </message>
    <message>
        <source>chord height (middle ordinate)</source>
        <translation>弦高</translation>
    </message>
    <message>
        <source>height of the arc above the middle of the chord; must be &gt; 0</source>
        <translation>弦的中点至圆弧的高度；必须 &gt; 0</translation>
    </message>
    <message>
        <source>track width</source>
        <translation>轮距</translation>
    </message>
    <message>
        <source>track width of the vehicle</source>
        <translation>车辆轮距</translation>
    </message>
    <message>
        <source>centre-of-mass height</source>
        <translation>质心高度</translation>
    </message>
    <message>
        <source>height of the vehicle&apos;s centre of mass; must be &gt; 0</source>
        <translation>车辆质心高度；必须 &gt; 0</translation>
    </message>
    <message>
        <source>critical rollover speed on a level road</source>
        <translation>汽车在水平路面侧翻的临界速度</translation>
    </message>
    <message>
        <source>r is the turning radius, the radius of the arc mark on the ground, from its chord length C and chord height L (7.3).</source>
        <translation>r 为转弯半径（或地面弧形痕迹半径），由弦长 C 和弦高 L 计算（7.3）。</translation>
    </message>
    <message>
        <source>The formula gives the speed at which a rigid vehicle tips over (lateral acceleration g·d/(2h)); it holds only if the tyres do not slide first, which needs φ ≥ d/(2h).</source>
        <translation>该公式给出刚性车辆发生侧翻的速度（侧向加速度 g·d/(2h)）；仅当轮胎不先侧滑时成立，即需 φ ≥ d/(2h)。</translation>
    </message>
    <message>
        <source>Printed reading (erratum G2): v = √(2gf(√(h + x/f) − √h)) × 3.6 as printed has the units m^0.75/s, and its value changes with the length unit; use it for comparison only</source>
        <translation>原文公式（勘误 G2）：按原文的 v = √(2gf(√(h + x/f) − √h)) × 3.6，单位为 m^0.75/s，其数值随长度单位而变；仅供比较</translation>
    </message>
    <message>
        <source>Run-off-road fall, first landing at the foot of the slope</source>
        <translation>路外坠车且汽车第一落地点为坡底</translation>
    </message>
    <message>
        <source>v = √(2g) × f × (√(h + x/f) − √h) × 3.6</source>
        <translation>v = √(2g) × f × (√(h + x/f) − √h) × 3.6</translation>
    </message>
    <message>
        <source>rolling resistance coefficient</source>
        <translation>滚动阻力系数</translation>
    </message>
    <message>
        <source>rolling resistance coefficient between the fallen car and the ground (Table B.5, 7.5.4)</source>
        <translation>汽车坠落后与地面的滚动阻力系数（表 B.5，7.5.4）</translation>
    </message>
    <message>
        <source>horizontal distance from the fall to the rest position</source>
        <translation>汽车坠落地点至停止地点的水平距离</translation>
    </message>
    <message>
        <source>horizontal distance from the point where the car left the road to the point where it stopped</source>
        <translation>汽车驶离路面处至停止处的水平距离</translation>
    </message>
    <message>
        <source>fall height</source>
        <translation>落下高度</translation>
    </message>
    <message>
        <source>height of the fall</source>
        <translation>坠落的高度</translation>
    </message>
    <message>
        <source>reading of the formula</source>
        <translation>计算公式</translation>
    </message>
    <message>
        <source>consistent: √(2g)·f·(…), row 9&apos;s formula with f (erratum G2); printed: √(2gf(…)) exactly as printed, for comparison, always with a warning</source>
        <translation>修正公式：√(2g)·f·(…)，即以 f 代入的序号 9 公式（勘误 G2）；原文公式：完全按原文 √(2gf(…))，仅供比较，始终附警告</translation>
    </message>
    <message>
        <source>consistent reading √(2g)·f·(…) (erratum G2)</source>
        <translation>修正公式 √(2g)·f·(…)</translation>
    </message>
    <message>
        <source>as printed √(2gf(…)) (for comparison)</source>
        <translation>原文公式 √(2gf(…))</translation>
    </message>
    <message>
        <source>speed of the car at the instant of the fall</source>
        <translation>汽车坠车前的瞬间速度</translation>
    </message>
    <message>
        <source>Empirical formula from frontal crash tests of cars against a concrete pole 25 cm in diameter (note of row 12): other objects, vehicles or impact configurations may give other speeds</source>
        <translation>该式为国外在轿车与直径 25 cm 的混凝土柱发生正面碰撞实验得到的经验公式（序号 12 注）：其他物体、车辆或碰撞形态可能得出不同的速度</translation>
    </message>
    <message>
        <source>speed from the plastic deformation (empirical)</source>
        <translation>由塑性变形量计算的速度（经验公式）</translation>
    </message>
    <message>
        <source>Car strikes a fixed object</source>
        <translation>轿车撞固定物</translation>
    </message>
    <message>
        <source>v = 67·l</source>
        <translation>v = 67·l</translation>
    </message>
    <message>
        <source>plastic deformation (residual crush) of the car&apos;s front</source>
        <translation>汽车前部的塑性变形量（残余变形）</translation>
    </message>
    <message>
        <source>speed of the car before it struck the fixed object</source>
        <translation>汽车撞固定物前的瞬间速度</translation>
    </message>
    <message>
        <source>Note: empirical formula from foreign frontal crash tests of cars against a concrete pole 25 cm in diameter.</source>
        <translation>注：该式为国外在轿车与直径25cm的混凝土柱发生正面碰撞实验得到的经验公式。</translation>
    </message>
    <message>
        <source>i = %1 %: on this downhill grade the body cannot come to rest with μ = %2; μ + i must be &gt; 0</source>
        <translation>i = %1 %：在此下坡上，μ = %2 时车体无法停止；μ + i 必须 &gt; 0</translation>
    </message>
    <message>
        <source>friction coefficient plus grade</source>
        <translation>摩擦系数与坡度之和</translation>
    </message>
    <message>
        <source>Body slides on the road after rollover</source>
        <translation>汽车翻车后车体在路面滑行</translation>
    </message>
    <message>
        <source>v = √(2g(μ ± i) × s) × 3.6</source>
        <translation>v = √(2g(μ ± i) × s) × 3.6</translation>
    </message>
    <message>
        <source>friction coefficient between the body and the road</source>
        <translation>车体与路面的摩擦系数</translation>
    </message>
    <message>
        <source>sliding friction coefficient between the overturned body and the road (Table B.2, 7.5.5)</source>
        <translation>翻车车身与路面的滑动摩擦系数（表 B.2，7.5.5）</translation>
    </message>
    <message>
        <source>road grade</source>
        <translation>坡度</translation>
    </message>
    <message>
        <source>road grade in percent: positive uphill, negative downhill (7.5.6)</source>
        <translation>路面坡度，以百分数输入：上坡为正，下坡为负（7.5.6）</translation>
    </message>
    <message>
        <source>slide distance of the body</source>
        <translation>车体在路面上的滑移距离</translation>
    </message>
    <message>
        <source>distance the overturned body slides on the road</source>
        <translation>翻车后车体在路面上滑行的距离</translation>
    </message>
    <message>
        <source>speed of the car before the rollover</source>
        <translation>汽车翻车前的瞬间速度</translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill; it is entered in percent and used as a fraction.</source>
        <translation>i 为坡度，上坡取“+”号，下坡取“−”号；以百分数输入，按小数计算。</translation>
    </message>
    <message>
        <source>h = %1 m: a rise of −h ≥ s = %2 m cannot be reached by a 45° vault; s + h must be &gt; 0</source>
        <translation>h = %1 m：上升高度 −h ≥ s = %2 m，45° 跳跃无法达到；s + h 必须 &gt; 0</translation>
    </message>
    <message>
        <source>The formula is the take-off speed of a 45° projectile (11.27 = 3.6·√9.8, erratum G5); the standard calls it experimental and allows it to be corrected: another take-off angle gives another speed</source>
        <translation>该公式为 45° 抛射的起跳速度（11.27 = 3.6·√9.8，勘误 G5）；标准称其为实验得到的经验公式，并允许修正：起跳角不同，速度也不同</translation>
    </message>
    <message>
        <source>coefficient (11.27 for g = 9.8)</source>
        <translation>系数（g = 9.8 时为 11.27）</translation>
    </message>
    <message>
        <source>horizontal distance plus fall height</source>
        <translation>水平距离与跌落高度之和</translation>
    </message>
    <message>
        <source>Rollover or vault after striking an obstacle</source>
        <translation>汽车撞障碍物后翻滚或跳跃</translation>
    </message>
    <message>
        <source>v = 11.27·s/√(s ± h), 11.27 = 3.6·√g with g = 9.8 (erratum G5)</source>
        <translation>v = 11.27·s/√(s ± h)，11.27 = 3.6·√g，g = 9.8（勘误 G5）</translation>
    </message>
    <message>
        <source>horizontal distance of the vault</source>
        <translation>翻滚或跳跃的水平距离</translation>
    </message>
    <message>
        <source>horizontal distance between the centre of mass at the impact and at the first ground contact after the rollover or vault</source>
        <translation>发生碰撞时车辆的质心位置与翻滚或跳跃后首次接触地面的质心位置之间的水平距离</translation>
    </message>
    <message>
        <source>vertical distance of the fall or rise</source>
        <translation>跌落或上升的垂直距离</translation>
    </message>
    <message>
        <source>vertical distance: positive for a fall, negative for a rise; s + h must be &gt; 0</source>
        <translation>垂直距离：跌落取正值，上升取负值；s + h 必须 &gt; 0</translation>
    </message>
    <message>
        <source>speed of the car before the rollover or vault</source>
        <translation>汽车翻滚或跳跃前的瞬间速度</translation>
    </message>
    <message>
        <source>Note: experimental formula; in practice it may be corrected.</source>
        <translation>注：该式为实验得到的经验公式，实际工作中可对其进行修正。</translation>
    </message>
    <message>
        <source>h is positive for a fall and negative for a rise (“+” and “−” of the printed s ± h).</source>
        <translation>h 跌落时取正值，上升时取负值（对应原文 s ± h 中的“+”号和“−”号）。</translation>
    </message>
    <message>
        <source>11.27 = 3.6·√9.8: the formula is exactly the take-off speed of a 45° projectile that lands s ahead and h below (erratum G5); CrashSpeed computes 3.6·√g.</source>
        <translation>11.27 = 3.6·√9.8：该公式恰为落点在前方 s、下方 h 处的 45° 抛射的起跳速度（勘误 G5）；CrashSpeed 按 3.6·√g 计算。</translation>
    </message>
    <message>
        <source>%1 expects %2 inputs</source>
        <translation>%1 需要 %2 个输入</translation>
    </message>
    <message>
        <source>the number of samples must be 1 to 100000000, not %1</source>
        <translation>样本数必须为 1 至 100000000，而不是 %1</translation>
    </message>
    <message>
        <source>%1 is a choice and cannot be uncertain</source>
        <translation>%1 为选项，不能设为不确定量</translation>
    </message>
    <message>
        <source>a correlation must name two different inputs</source>
        <translation>相关系数必须指定两个不同的输入</translation>
    </message>
    <message>
        <source>the correlation %1,%2 needs both inputs to be normal (MEAN~SD)</source>
        <translation>相关 %1,%2 要求两个输入均为正态分布（MEAN~SD）</translation>
    </message>
    <message>
        <source>the correlation %1,%2 = %3 must lie strictly between −1 and 1</source>
        <translation>相关系数 %1,%2 = %3 必须严格介于 −1 与 1 之间</translation>
    </message>
    <message>
        <source>a percentile must be 0 to 100, not %1</source>
        <translation>百分位数必须为 0 至 100，而不是 %1</translation>
    </message>
    <message>
        <source>the correlation matrix is not positive definite</source>
        <translation>相关系数矩阵不是正定矩阵</translation>
    </message>
    <message>
        <source>%1 = &quot;%2&quot; is not a number: write a number such as 0.6 or 1e3%3, or a range LO..HI</source>
        <translation>%1 = &quot;%2&quot; 不是数值：请输入数值，如 0.6 或 1e3%3，或范围 LO..HI</translation>
    </message>
    <message>
        <source>%1 = &quot;%2&quot; is not one of the choices: %3</source>
        <translation>%1 = &quot;%2&quot; 不是可选项之一：%3</translation>
    </message>
    <message>
        <source>The throw angles θ1 and θp, for which the row prints no unit, are entered in degrees, like the angles of rows 3, 4 and 7.</source>
        <translation>本序号未注明被抛出的角度 θ1、θp 的单位，与序号 3、4、7 的角度一样按度输入。</translation>
    </message>
    <message>
        <source>Table 1 – field tests [4], Searle method</source>
        <translation>表 1 – 现场试验 [4]，Searle 法</translation>
    </message>
    <message>
        <source>v_C0 min</source>
        <translation>v_C0 最小</translation>
    </message>
    <message>
        <source>v_C0 max</source>
        <translation>v_C0 最大</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <source>brake off</source>
        <translation>未制动</translation>
    </message>
    <message>
        <source>Table 2 – real collisions [12], Searle method with known flying distance</source>
        <translation>表 2 – 实际碰撞事故 [12]，已知飞行距离的 Searle 法</translation>
    </message>
    <message>
        <source>μ min</source>
        <translation>μ 最小</translation>
    </message>
    <message>
        <source>μ max</source>
        <translation>μ 最大</translation>
    </message>
    <message>
        <source>μ max marked * in the paper: v_C0 max from eq. (30) with μ min</source>
        <translation>文献中标 * 的 μ 最大值：v_C0 最大值由式 (30) 以 μ 最小值计算</translation>
    </message>
    <message>
        <source>Table 6 – PC-Crash simulations, Searle method</source>
        <translation>表 6 – PC-Crash 仿真，Searle 法</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>Table 7 – PC-Crash simulations, known impact-to-ground distance</source>
        <translation>表 7 – PC-Crash 仿真，已知碰撞点至第一落地点距离</translation>
    </message>
    <message>
        <source>v_C0</source>
        <translation>v_C0</translation>
    </message>
    <message>
        <source>Table 8 – PC-Crash simulations, Searle method with known flying distance</source>
        <translation>表 8 – PC-Crash 仿真，已知飞行距离的 Searle 法</translation>
    </message>
    <message>
        <source>μ</source>
        <translation>μ</translation>
    </message>
    <message>
        <source>erratum B13: the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h</source>
        <translation>勘误 B13：四次方程的最小正根为 μ = 0.359，得 22.68 / 24.10 km/h</translation>
    </message>
    <message>
        <source>coefficient of variation of h</source>
        <translation>h 的变异系数</translation>
    </message>
    <message>
        <source>coefficient of variation of sp</source>
        <translation>sp 的变异系数</translation>
    </message>
    <message>
        <source>coefficient of variation of s0</source>
        <translation>s0 的变异系数</translation>
    </message>
    <message>
        <source>coefficient of variation of p</source>
        <translation>p 的变异系数</translation>
    </message>
    <message>
        <source>coefficient of variation of θ</source>
        <translation>θ 的变异系数</translation>
    </message>
    <message>
        <source>coefficient of variation of μ</source>
        <translation>μ 的变异系数</translation>
    </message>
    <message>
        <source>Batista (2008) eq. (23), as transcribed</source>
        <translation>Batista (2008) 式 (23)（据转录本）</translation>
    </message>
    <message>
        <source>Batista (2008) §3.2, eqs. (38)–(40)</source>
        <translation>Batista (2008) §3.2，式 (38)–(40)</translation>
    </message>
    <message>
        <source>“the above relation is reduced to a quadratic equation”: both roots of (39) implied valid</source>
        <translation>“上述关系化为一个二次方程”：暗示式 (39) 的两个根都有效</translation>
    </message>
    <message>
        <source>(38) equates (36) with (21), whose closed form squares v_x+ of eq. (12): a root with v_x+ &lt; 0 (the pedestrian would stop at landing) is extraneous and rejected, for (39), the quartic (45) and (43) alike. At Fig. 7&apos;s data the other root tanθ = 3.396 (73.59°, vc0 65.64 km/h) gives sP = 11.90 m through Fig. 2&apos;s analysis, not 16 m</source>
        <translation>式 (38) 令式 (36) 与式 (21) 相等，而式 (21) 的闭合式对式 (12) 的 v_x+ 取了平方：v_x+ &lt; 0（行人落地时即会停止）的根是增根，予以舍弃；式 (39)、四次方程 (45) 与式 (43) 一律如此。按图 7 的数据，另一个根 tanθ = 3.396（73.59°，vc0 65.64 km/h）经图 2 的分析得到 sP = 11.90 m，而不是 16 m</translation>
    </message>
    <message>
        <source>negative: not a friction coefficient</source>
        <translation>负值：不是摩擦系数</translation>
    </message>
    <message>
        <source>zero: not a friction coefficient</source>
        <translation>零：不是摩擦系数</translation>
    </message>
    <message>
        <source>outside the geometry: s1 + p·h = %1 m ≤ 0 (eq. (36))</source>
        <translation>超出几何范围：s1 + p·h = %1 m ≤ 0（式 (36)）</translation>
    </message>
    <message>
        <source>outside the geometry: s1·tanθ + h = %1 m ≤ 0 (eq. (36))</source>
        <translation>超出几何范围：s1·tanθ + h = %1 m ≤ 0（式 (36)）</translation>
    </message>
    <message>
        <source>outside the geometry: 1 − p·tanθ = %1 ≤ 0 (eq. (36))</source>
        <translation>超出几何范围：1 − p·tanθ = %1 ≤ 0（式 (36)）</translation>
    </message>
    <message>
        <source>outside the geometry: 1 + μ·tanθ = %1 ≤ 0 (eq. (21))</source>
        <translation>超出几何范围：1 + μ·tanθ = %1 ≤ 0（式 (21)）</translation>
    </message>
    <message>
        <source>outside the model: p + μ = %1 ≤ 0, the pedestrian would not come to rest</source>
        <translation>超出模型范围：p + μ = %1 ≤ 0，行人不会停下</translation>
    </message>
    <message>
        <source>outside the model: sP − s0 − μ·h = %1 m ≤ 0 (eq. (21))</source>
        <translation>超出模型范围：sP − s0 − μ·h = %1 m ≤ 0（式 (21)）</translation>
    </message>
    <message>
        <source>extraneous: the pedestrian would stop at landing, v_x+ = %1 km/h &lt; 0 (erratum B17)</source>
        <translation>增根：行人落地时即会停止，v_x+ = %1 km/h &lt; 0（勘误 B17）</translation>
    </message>
    <message>
        <source>extraneous: its forward analysis (Fig. 2) gives s0 + s1 = %1 m and sP = %2 m (erratum B17)</source>
        <translation>增根：其正向分析（图 2）得到 s0 + s1 = %1 m、sP = %2 m（勘误 B17）</translation>
    </message>
    <message>
        <source>used by the results</source>
        <translation>结果采用此根</translation>
    </message>
    <message>
        <source>root of (39)</source>
        <translation>式 (39) 的根</translation>
    </message>
    <message>
        <source>physical: given as the other root (θ alt)</source>
        <translation>物理解：作为另一个根给出（θ alt）</translation>
    </message>
    <message>
        <source>Eq. (39) has two physical roots (each gives back s0 + s1 and sP): the results use the flatter launch θ = %1°; the steeper one (θ = %2°) is given as the other root (θ alt, output theta_alt)</source>
        <translation>式 (39) 有两个物理解（均能复现 s0 + s1 与 sP）：结果采用较平缓的抛射 θ = %1°；较陡的根（θ = %2°）作为另一个根给出（θ alt，输出量 theta_alt）</translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: the pedestrian would stop at landing (v_x+ = %3 km/h &lt; 0, erratum B17)</source>
        <translation>%1 无定义：式 (39) 的另一个根 tanθ = %2 为增根：行人落地时即会停止（v_x+ = %3 km/h &lt; 0，勘误 B17）</translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: it does not give back s0 + s1 and sP (erratum B17)</source>
        <translation>%1 无定义：式 (39) 的另一个根 tanθ = %2 为增根：不能复现 s0 + s1 与 sP（勘误 B17）</translation>
    </message>
    <message>
        <source>%1 is undefined: the other root of eq. (39), tanθ = %2, is outside the geometry of eqs. (36) and (21)</source>
        <translation>%1 无定义：式 (39) 的另一个根 tanθ = %2 超出式 (36) 与式 (21) 的几何范围</translation>
    </message>
    <message>
        <source>launch angle (flatter physical root)</source>
        <translation>抛射角（较平缓的物理解）</translation>
    </message>
    <message>
        <source>launch angle of the other physical root (none when that root is extraneous)</source>
        <translation>另一个物理解对应的抛射角（该根为增根时无）</translation>
    </message>
    <message>
        <source>A root tanθ of (39) is a solution only when s1·tanθ + h &gt; 0, 1 − p·tanθ &gt; 0, 1 + μ·tanθ &gt; 0 and the pedestrian still slides at landing (v_x+ ≥ 0 in eq. (12)): its forward analysis (Fig. 2) then gives back s0 + s1 and sP. Eq. (38) squares v_x+, so a root with v_x+ &lt; 0 is extraneous (erratum B17).</source>
        <translation>式 (39) 的根 tanθ 只有在 s1·tanθ + h &gt; 0、1 − p·tanθ &gt; 0、1 + μ·tanθ &gt; 0 且行人落地后仍在滑移（式 (12) 中 v_x+ ≥ 0）时才是解：此时其正向分析（图 2）能复现 s0 + s1 与 sP。式 (38) 对 v_x+ 取了平方，因此 v_x+ &lt; 0 的根是增根（勘误 B17）。</translation>
    </message>
    <message>
        <source>At Fig. 7&apos;s data the root tanθ = 0.2873 (θ = 16.03°) is used; the other root, tanθ = 3.396 (73.59°), is extraneous: thrown at that angle the pedestrian would stop at landing, 11.90 m from the first contact instead of 16 m.</source>
        <translation>按图 7 的数据采用根 tanθ = 0.2873（θ = 16.03°）；另一个根 tanθ = 3.396（73.59°）是增根：以该角度抛出时行人落地即停止，停在距碰撞点 11.90 m 处，而不是 16 m。</translation>
    </message>
    <message>
        <source>real root of the quartic (45)</source>
        <translation>四次方程 (45) 的实根</translation>
    </message>
    <message>
        <source>physical, not used: μ_min is the smallest physical root</source>
        <translation>物理解，未采用：μ_min 取最小的物理解</translation>
    </message>
    <message>
        <source>root of (43), horizontal launch</source>
        <translation>式 (43) 的根（水平抛射）</translation>
    </message>
    <message>
        <source>physical, not used: the results take the smaller physical root</source>
        <translation>物理解，未采用：结果取较小的物理解</translation>
    </message>
    <message>
        <source>The quartic (45) has no physical root for s_ground = %1 m and sp = %2 m: no positive friction coefficient gives them back through the forward analysis of Fig. 2</source>
        <translation>s_ground = %1 m、sp = %2 m 时四次方程 (45) 无物理解：没有正的摩擦系数能通过图 2 的正向分析复现这两个距离</translation>
    </message>
    <message>
        <source>%1 is undefined: eq. (43) has no physical root for these inputs (a positive μ that gives back s0 + s1 and sP with θ = 0)</source>
        <translation>%1 无定义：对这些输入，式 (43) 无物理解（即 θ = 0 时能复现 s0 + s1 与 sP 的正 μ）</translation>
    </message>
    <message>
        <source>The quartic is solved for all its real roots; μ_min is the smallest positive root that is a solution, as the paper&apos;s Newton iteration from 0.5 finds for Fig. 8 (roots −2.1725, −0.6802, 0.4278, 1.5602).</source>
        <translation>求出四次方程的全部实根；μ_min 为其中是解的最小正根，与论文从 0.5 起的牛顿迭代对图 8 所得结果相同（根为 −2.1725、−0.6802、0.4278、1.5602）。</translation>
    </message>
    <message>
        <source>A root μ of the quartic (with tanθ = μ) or of (43) (with θ = 0) is a solution only when its forward analysis (Fig. 2) gives back s0 + s1 and sP: the pedestrian must still slide at landing (v_x+ ≥ 0 in eq. (12)), since (38) squares v_x+ (erratum B17). At Fig. 8&apos;s data the larger root of (43), μ = 11.93, is extraneous.</source>
        <translation>四次方程的根 μ（取 tanθ = μ）或式 (43) 的根（取 θ = 0）只有在其正向分析（图 2）能复现 s0 + s1 与 sP 时才是解：行人落地后必须仍在滑移（式 (12) 中 v_x+ ≥ 0），因为式 (38) 对 v_x+ 取了平方（勘误 B17）。按图 8 的数据，式 (43) 的较大根 μ = 11.93 是增根。</translation>
    </message>
    <message>
        <source>%1 = %2..%3 is not a valid range: its lower end %2 exceeds its upper end %3; write the lower end first, %3..%2</source>
        <translation>%1 = %2..%3 不是有效的范围：下限 %2 大于上限 %3；应先写下限，即 %3..%2</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a sliding adhesion coefficient of 0 a sliding car would never stop, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3；滑动附着系数为 0 时滑移的汽车永远不会停止，滑移距离无法得出车速（碰撞后未滑移的汽车，请将其滑移距离输入为 0）</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; a correction factor of 0 would mean that no wheel brakes, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3；修正值为 0 意味着没有车轮制动，滑移距离无法得出车速（碰撞后未滑移的汽车，请将其滑移距离输入为 0）</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a friction coefficient of 0 a sliding body would not come to rest (on an uphill grade it would stop only for an instant and slide back), so the distance to its rest position gives no speed</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3；摩擦系数为 0 时滑动的物体不会静止（在上坡路面上只会瞬间停住随即滑回），到静止位置的距离无法得出速度</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a rolling resistance coefficient of 0 the car would roll on after landing without stopping, so the distance to its rest position gives no speed</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3；滚动阻力系数为 0 时汽车落地后会一直滚动而不停止，到静止位置的距离无法得出车速</translation>
    </message>
    <message>
        <source>%1 = %2%3 is outside its valid range: it must be %4 and %5%3; η is the ratio of the pedestrian&apos;s launch speed to the common post-impact speed (eq. (4), about 1): at 0 the pedestrian would not be thrown and eq. (24) divides by η, and the model is not meant for η below 0.2</source>
        <translation>%1 = %2%3 超出有效范围：应 %4 且 %5%3；η 为行人抛射速度与碰撞后共同速度之比（式 (4)，约为 1）：η 为 0 时行人不会被抛出，且式 (24) 以 η 为除数；本模型不适用于 η 小于 0.2 的情形</translation>
    </message>
    <message>
        <source>speed of car 1 at the instant of the accident, positive in car 1&apos;s direction of travel</source>
        <translation>1 车事故瞬间车速，以 1 车行驶方向为正</translation>
    </message>
    <message>
        <source>speed of car 2 at the instant of the accident, positive in car 2&apos;s own direction of travel, towards car 1 (opposite to car 1&apos;s direction)</source>
        <translation>2 车事故瞬间车速，以 2 车自身行驶方向（朝向 1 车，与 1 车行驶方向相反）为正</translation>
    </message>
    <message>
        <source>Directions: v1 is measured in car 1&apos;s direction of travel and v2 in car 2&apos;s own direction, towards car 1 (the cars meet head-on): a positive v2 means that car 2 was moving towards car 1. In a frame along car 1&apos;s direction of travel, car 2&apos;s velocity is −v2 (e.g. v2 = +17.0 km/h is −4.7 m/s there).</source>
        <translation>方向：v1 以 1 车行驶方向为正，v2 以 2 车自身行驶方向（朝向 1 车，两车迎面相撞）为正：v2 为正表示 2 车朝 1 车行驶。在以 1 车行驶方向为正的坐标中，2 车的速度为 −v2（例如 v2 = +17.0 km/h 即该坐标中的 −4.7 m/s）。</translation>
    </message>
    <message>
        <source>rolling resistance coefficient of the struck car (measured, or from Table B.5, 7.5.4); 0: no rolling resistance, its roll after the impact takes no energy</source>
        <translation>被碰撞车的滚动阻力系数（实测，或查表 B.5，见 7.5.4）；0 表示无滚动阻力，碰撞后的滚动不消耗能量</translation>
    </message>
    <message>
        <source>%1: a triangular distribution needs min ≤ mode ≤ max and min &lt; max, not %2, %3, %4</source>
        <translation>%1：三角分布要求 最小值 ≤ 众数 ≤ 最大值 且 最小值 &lt; 最大值，而不是 %2、%3、%4</translation>
    </message>
    <message>
        <source>%1: a normal distribution needs a finite mean and a positive standard deviation, not %2~%3</source>
        <translation>%1：正态分布要求均值有限、标准差为正，而不是 %2~%3</translation>
    </message>
    <message>
        <source>%1: the normal distribution %2~%3 lies almost entirely outside the valid range</source>
        <translation>%1：正态分布 %2~%3 几乎完全落在有效范围之外</translation>
    </message>
    <message>
        <source>the normal distributions together lie almost entirely outside the valid ranges: almost no sample falls inside all of them</source>
        <translation>这些正态分布合在一起几乎完全落在有效范围之外：几乎没有样本能同时落入所有范围</translation>
    </message>
    <message>
        <source>angle in radians</source>
        <translation>以弧度计的角度</translation>
    </message>
    <message>
        <source>the percentage as a fraction</source>
        <translation>百分数化为小数</translation>
    </message>
    <message>
        <source>road angle, p = tan α</source>
        <translation>道路坡角，p = tan α</translation>
    </message>
    <message>
        <source>cosine of the road angle</source>
        <translation>道路坡角的余弦</translation>
    </message>
    <message>
        <source>sine of the road angle</source>
        <translation>道路坡角的正弦</translation>
    </message>
    <message>
        <source>horizontal velocity at the ground impact</source>
        <translation>落地时水平速度</translation>
    </message>
    <message>
        <source>vertical velocity at the ground impact (negative: downwards)</source>
        <translation>落地时竖直速度（负值向下）</translation>
    </message>
    <message>
        <source>horizontal velocity after the ground impact (negative: the pedestrian stops at landing)</source>
        <translation>落地后水平速度（负值：行人落地即停止）</translation>
    </message>
    <message>
        <source>total throw distance</source>
        <translation>总抛距</translation>
    </message>
    <message>
        <source>minimum launch speed, at tan θ = μ</source>
        <translation>抛射速度最小值，在 tan θ = μ 处</translation>
    </message>
    <message>
        <source>maximum launch speed, at θ = 0 (or θ = θ*)</source>
        <translation>抛射速度最大值，在 θ = 0（或 θ = θ*）处</translation>
    </message>
    <message>
        <source>(s1 + p·h)², the left-hand factor of the compatibility equation (38)</source>
        <translation>(s1 + p·h)²，相容方程 (38) 左边的因子</translation>
    </message>
    <message>
        <source>root of the quadratic (39) in tan θ</source>
        <translation>关于 tan θ 的二次方程 (39) 的根</translation>
    </message>
    <message>
        <source>s1·tan θ + h, must be &gt; 0: the geometry of (36)</source>
        <translation>s1·tan θ + h，必须 &gt; 0：式 (36) 的几何条件</translation>
    </message>
    <message>
        <source>1 − p·tan θ, must be &gt; 0: the geometry of (36)</source>
        <translation>1 − p·tan θ，必须 &gt; 0：式 (36) 的几何条件</translation>
    </message>
    <message>
        <source>1 + μ·tan θ, must be &gt; 0: the geometry of (21)</source>
        <translation>1 + μ·tan θ，必须 &gt; 0：式 (21) 的几何条件</translation>
    </message>
    <message>
        <source>launch speed for this root</source>
        <translation>该根对应的抛射速度</translation>
    </message>
    <message>
        <source>launch angle of this root</source>
        <translation>该根对应的抛射角</translation>
    </message>
    <message>
        <source>p + μ, must be &gt; 0: the pedestrian comes to rest</source>
        <translation>p + μ，必须 &gt; 0：行人才会停下</translation>
    </message>
    <message>
        <source>sP − s0 − μh, must be &gt; 0: the domain of (21)</source>
        <translation>sP − s0 − μh，必须 &gt; 0：式 (21) 的定义域</translation>
    </message>
    <message>
        <source>1 − p·μ, must be &gt; 0: the geometry of (36) at tan θ = μ</source>
        <translation>1 − p·μ，必须 &gt; 0：tan θ = μ 时式 (36) 的几何条件</translation>
    </message>
    <message>
        <source>launch angle of this root, tan θ = μ</source>
        <translation>该根对应的抛射角，tan θ = μ</translation>
    </message>
    <message>
        <source>4(p + μ)(sP − s0 − μh), the right-hand factor of (38)</source>
        <translation>4(p + μ)(sP − s0 − μh)，式 (38) 右边的因子</translation>
    </message>
    <message>
        <source>coefficient A of the quadratic (39) in tan θ</source>
        <translation>关于 tan θ 的二次方程 (39) 的系数 A</translation>
    </message>
    <message>
        <source>coefficient B of the quadratic (39) in tan θ</source>
        <translation>关于 tan θ 的二次方程 (39) 的系数 B</translation>
    </message>
    <message>
        <source>coefficient C of the quadratic (39) in tan θ</source>
        <translation>关于 tan θ 的二次方程 (39) 的系数 C</translation>
    </message>
    <message>
        <source>the admissible root of (39) with the smaller tan θ</source>
        <translation>式 (39) 的可接受的根中 tan θ 较小的一个</translation>
    </message>
    <message>
        <source>smallest positive root of the quartic (45)</source>
        <translation>四次方程 (45) 的最小正根</translation>
    </message>
    <message>
        <source>next positive root of (45): the smallest of the deflated polynomial</source>
        <translation>式 (45) 的下一个正根：即降阶后多项式的最小正根</translation>
    </message>
    <message>
        <source>coefficient of (45) with the rejected roots divided out</source>
        <translation>式 (45) 除去已舍弃根的因式后的系数</translation>
    </message>
    <message>
        <source>maximum vehicle impact speed in m/s</source>
        <translation>碰撞瞬间车速最大值，单位 m/s</translation>
    </message>
    <message>
        <source>discriminant of (43)</source>
        <translation>式 (43) 的判别式</translation>
    </message>
    <message>
        <source>cosine of the launch angle</source>
        <translation>抛射角的余弦</translation>
    </message>
    <message>
        <source>sine of the launch angle</source>
        <translation>抛射角的正弦</translation>
    </message>
    <message>
        <source>vehicle impact speed in m/s</source>
        <translation>碰撞瞬间车速，单位 m/s</translation>
    </message>
    <message>
        <source>common post-impact speed of vehicle and pedestrian</source>
        <translation>车辆与行人碰撞后的共同速度</translation>
    </message>
    <message>
        <source>pedestrian launch speed</source>
        <translation>行人抛射速度</translation>
    </message>
    <message>
        <source>tangent of the launch angle</source>
        <translation>抛射角的正切</translation>
    </message>
    <message>
        <source>speed of the vehicle (the pedestrian&apos;s launch speed) √(2g)·μp·(√(h + x/μp) − √h) in m/s, computed as √(2g)·x/(√(h + x/μp) + √h)</source>
        <translation>汽车速度（即行人抛射速度）√(2g)·μp·(√(h + x/μp) − √h)，单位 m/s，按 √(2g)·x/(√(h + x/μp) + √h) 计算</translation>
    </message>
    <message>
        <source>consistent reading: row 9&apos;s formula with f, √(2g)·f·(√(h + x/f) − √h) (erratum G2)</source>
        <translation>修正公式：以 f 代入的序号 9 公式，√(2g)·f·(√(h + x/f) − √h)（勘误 G2）</translation>
    </message>
    <message>
        <source>printed reading: √(2gf(√(h + x/f) − √h)) exactly as printed, for comparison (erratum G2)</source>
        <translation>原文公式：完全按原文 √(2gf(√(h + x/f) − √h))，仅供比较（勘误 G2）</translation>
    </message>
    <message>
        <source>speed of the car √(2g)·f·(√(h + x/f) − √h) in m/s (erratum G2), computed as √(2g)·x/(√(h + x/f) + √h)</source>
        <translation>汽车速度 √(2g)·f·(√(h + x/f) − √h)，单位 m/s（勘误 G2），按 √(2g)·x/(√(h + x/f) + √h) 计算</translation>
    </message>
    <message>
        <source>the printed formula √(2gf(√(h + x/f) − √h)) before × 3.6, computed as √(2gx/(√(h + x/f) + √h)); its units are m^0.75/s, not a speed (erratum G2)</source>
        <translation>原文公式 √(2gf(√(h + x/f) − √h))（× 3.6 之前），按 √(2gx/(√(h + x/f) + √h)) 计算；其单位为 m^0.75/s，不是速度单位（勘误 G2）</translation>
    </message>
    <message>
        <source>the rider landed in front of the struck car: his mass moves with the motorcycle, 1 + m1/(m2 + mp)</source>
        <translation>骑车人落在被碰撞车前：其质量随摩托车运动，1 + m1/(m2 + mp)</translation>
    </message>
    <message>
        <source>the rider passed over the struck car&apos;s roof: 1 + m1/m2</source>
        <translation>骑车人越过被碰撞车顶：1 + m1/m2</translation>
    </message>
    <message>
        <source>consistent reading: the rider&apos;s throw speed is row 9&apos;s formula √(2g)·μp·(√(h + sp/μp) − √h) (erratum G1)</source>
        <translation>修正公式：骑车人抛出速度采用序号 9 的公式 √(2g)·μp·(√(h + sp/μp) − √h)（勘误 G1）</translation>
    </message>
    <message>
        <source>printed reading: the rider term √(2gμp)·(√(h + sp/μp) − √h) exactly as printed, for comparison (erratum G1)</source>
        <translation>原文公式：骑车人项完全按原文 √(2gμp)·(√(h + sp/μp) − √h)，仅供比较（勘误 G1）</translation>
    </message>
    <message>
        <source>throw speed of the rider √(2g)·μp·(√(h + sp/μp) − √h) (row 9&apos;s formula, erratum G1), computed as √(2g)·sp/(√(h + sp/μp) + √h)</source>
        <translation>骑车人抛出速度 √(2g)·μp·(√(h + sp/μp) − √h)（序号 9 的公式，勘误 G1），按 √(2g)·sp/(√(h + sp/μp) + √h) 计算</translation>
    </message>
    <message>
        <source>rider term as printed √(2gμp)·(√(h + sp/μp) − √h) (erratum G1), computed as √(2g)·sp/(√(μp·h + sp) + √(μp·h))</source>
        <translation>原文的骑车人项 √(2gμp)·(√(h + sp/μp) − √h)（勘误 G1），按 √(2g)·sp/(√(μp·h + sp) + √(μp·h)) 计算</translation>
    </message>
    <message>
        <source>Fig. A.1 selected: x1 = y10/y11 × (x10 + x11)/2</source>
        <translation>选用图 A.1：x1 = y10/y11 × (x10 + x11)/2</translation>
    </message>
    <message>
        <source>Fig. A.2 selected: x1 = (x10 + x11)/2</source>
        <translation>选用图 A.2：x1 = (x10 + x11)/2</translation>
    </message>
    <message>
        <source>car 2 keeps its own direction after the impact: the “−” sign of note 2</source>
        <translation>碰撞后 2 车沿原有方向运动：取注 2 的“−”号</translation>
    </message>
    <message>
        <source>car 2 moves with car 1 in car 1&apos;s direction after the impact: the “+” sign of note 2</source>
        <translation>碰撞后 2 车随 1 车沿 1 车方向运动：取注 2 的“+”号</translation>
    </message>
    <message>
        <source>The standard prints v = √(2gf(√(h + x/f) − √h)) × 3.6, whose units are not a speed; CrashSpeed uses √(2g)·f·(√(h + x/f) − √h) × 3.6, row 9&apos;s formula with f (erratum G2). The reading “as printed” reproduces the printed formula, for comparison only.</source>
        <translation>标准原文为 v = √(2gf(√(h + x/f) − √h)) × 3.6，其单位不是速度单位；CrashSpeed 采用 √(2g)·f·(√(h + x/f) − √h) × 3.6，即以 f 代入的序号 9 公式（勘误 G2）。选用“原文公式”时按标准原文计算，仅供比较。</translation>
    </message>
    <message>
        <source>The rider term is the rider&apos;s throw speed of row 9, √(2g)·μp·(√(h + sp/μp) − √h); the standard prints √(2gμp) in place of √(2g)·μp (erratum G1). The reading “as printed” reproduces the printed formula, for comparison only.</source>
        <translation>骑车人项为序号 9 的骑车人抛出速度 √(2g)·μp·(√(h + sp/μp) − √h)；标准原文以 √(2gμp) 代替了 √(2g)·μp（勘误 G1）。选用“原文公式”时按标准原文计算，仅供比较。</translation>
    </message>
    <message>
        <source>%1 takes its value from %2 of calculation %3, which has no value</source>
        <translation>%1 取自计算 %3 的 %2，而该值不存在</translation>
    </message>
    <message>
        <source>calculation %1: %2 is not a numeric input and cannot be linked</source>
        <translation>计算 %1：%2 不是数值参数，不能链接</translation>
    </message>
    <message>
        <source>calculation %1: %2 is linked to calculation %3, which is not another calculation of this case</source>
        <translation>计算 %1：%2 链接到计算 %3，但它不是本案的另一项计算</translation>
    </message>
    <message>
        <source>calculation %1: %2 is linked to an output that calculation %3 does not have</source>
        <translation>计算 %1：%2 链接到计算 %3 没有的结果</translation>
    </message>
    <message>
        <source>calculation %1: %2 is in %3 but %4 of calculation %5 is in %6; a link joins quantities of the same unit</source>
        <translation>计算 %1：%2 的单位为 %3，而计算 %5 的 %4 的单位为 %6；链接只能连接单位相同的量</translation>
    </message>
    <message>
        <source>the links of calculation %1 form a cycle: a calculation cannot take its input from its own result</source>
        <translation>计算 %1 的链接构成循环：计算不能以自身的结果作为参数</translation>
    </message>
    <message>
        <source>road grade in percent: positive uphill, negative downhill (7.5.6; the sign rule of Table A.1 row 13)</source>
        <translation>坡度，以百分数输入：上坡为正，下坡为负（7.5.6；同表 A.1 序号 13 的符号规定）</translation>
    </message>
    <message>
        <source>Segment %1: φ%1·k%1 + i/100 = %2 × %3 + (%4)/100 = %5 ≤ 0, so the vehicle does not decelerate on this downhill grade (a%1 = g·(φ%1·k%1 + i/100) ≤ 0); on a braked segment (s%1 &gt; 0) φ%1·k%1 + i/100 must be &gt; 0</source>
        <translation>分段 %1：φ%1·k%1 + i/100 = %2 × %3 + (%4)/100 = %5 ≤ 0，车辆在此下坡上不减速（a%1 = g·(φ%1·k%1 + i/100) ≤ 0）；制动分段（s%1 &gt; 0）上 φ%1·k%1 + i/100 必须 &gt; 0</translation>
    </message>
    <message>
        <source>deceleration on the segment, g·(φk + i/100)</source>
        <translation>该分段的减速度 g·(φk + i/100)</translation>
    </message>
    <message>
        <source>deceleration the segment would have; not used: its length is 0</source>
        <translation>该分段的减速度；不参与计算：分段长度为 0</translation>
    </message>
    <message>
        <source>braking time on the segment</source>
        <translation>该分段的制动时间</translation>
    </message>
    <message>
        <source>braking time on the segment, from v = v0 + at</source>
        <translation>该分段的制动时间，由 v = v0 + at 求得</translation>
    </message>
    <message>
        <source>SEGMENT 1 (where braking starts)</source>
        <translation>分段 1（制动开始处）</translation>
    </message>
    <message>
        <source>SEGMENT 2 (unused while s2 = 0)</source>
        <translation>分段 2（s2 = 0 时不用）</translation>
    </message>
    <message>
        <source>SEGMENT 3 (last; unused while s3 = 0)</source>
        <translation>分段 3（最后一段；s3 = 0 时不用）</translation>
    </message>
    <message>
        <source>length of segment 1</source>
        <translation>分段 1 长度</translation>
    </message>
    <message>
        <source>length of the braked segment, from the tyre marks (7.5.3); 0: the segment is not used</source>
        <translation>制动分段的长度，按轮胎痕迹确定（7.5.3）；0 表示不用该分段</translation>
    </message>
    <message>
        <source>Speed before braking over up to three braked segments</source>
        <translation>依据制动痕迹分段（至多三段）计算制动前车速</translation>
    </message>
    <message>
        <source>v0 = 3.6·√((v_end/3.6)² + 2·Σ aj·sj), aj = g·(φj·kj + i/100)</source>
        <translation>v0 = 3.6·√((v_end/3.6)² + 2·Σ aj·sj)，aj = g·(φj·kj + i/100)</translation>
    </message>
    <message>
        <source>speed at the end of braking</source>
        <translation>制动结束时车速</translation>
    </message>
    <message>
        <source>speed at the end of the last braked segment: 0 when the vehicle stopped, else e.g. the speed at the instant of the accident</source>
        <translation>最后一个制动分段结束时的车速：车辆停止时为 0，否则例如取事故瞬间车速</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 1</source>
        <translation>滑动附着系数（分段 1）</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 1</source>
        <translation>附着系数修正值（分段 1）</translation>
    </message>
    <message>
        <source>length of segment 1, where braking starts, from the tyre marks (7.5.3); must be &gt; 0</source>
        <translation>制动开始处分段 1 的长度，按轮胎痕迹确定（7.5.3）；必须 &gt; 0</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 2</source>
        <translation>滑动附着系数（分段 2）</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 2</source>
        <translation>附着系数修正值（分段 2）</translation>
    </message>
    <message>
        <source>length of segment 2</source>
        <translation>分段 2 长度</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient, segment 3</source>
        <translation>滑动附着系数（分段 3）</translation>
    </message>
    <message>
        <source>adhesion coefficient correction factor, segment 3</source>
        <translation>附着系数修正值（分段 3）</translation>
    </message>
    <message>
        <source>length of segment 3</source>
        <translation>分段 3 长度</translation>
    </message>
    <message>
        <source>speed at the start of braking</source>
        <translation>制动前车速（制动开始时车速）</translation>
    </message>
    <message>
        <source>speed at the end of segment 1</source>
        <translation>分段 1 结束时车速</translation>
    </message>
    <message>
        <source>speed at the end of segment 2</source>
        <translation>分段 2 结束时车速</translation>
    </message>
    <message>
        <source>braking time</source>
        <translation>制动时间</translation>
    </message>
    <message>
        <source>Segment 1 is where braking starts, segment 3 the last before the speed v_end; each segment j decelerates at aj = g·(φj·kj + i/100) (5.2.2 with the grade) over its length sj, and v² − v0² = 2as′ (5.2.1) gives the speed at its start.</source>
        <translation>分段 1 为制动开始处，分段 3 为车速 v_end 之前的最后一段；分段 j 在其长度 sj 上以减速度 aj = g·(φj·kj + i/100)（5.2.2，计入坡度）减速，由 v² − v0² = 2as′（5.2.1）求其起点车速。</translation>
    </message>
    <message>
        <source>A segment of length 0 is not braked: its φ and k are not used (segments 2 and 3 have length 0 by default). The speed at the end of segment 2 is then v_end when segment 3 is not used.</source>
        <translation>长度为 0 的分段未制动：其 φ 与 k 不参与计算（分段 2、3 的长度默认为 0）。分段 3 不用时，分段 2 结束时车速即为 v_end。</translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction. On a braked segment φk + i/100 must be &gt; 0.</source>
        <translation>i 为坡度，上坡取“+”号，下坡取“−”号（同表 A.1 序号 13）；以百分数输入，按小数计算。制动分段上 φk + i/100 必须 &gt; 0。</translation>
    </message>
    <message>
        <source>The braking time is Σ (v_start − v_end)j / aj, from v = v0 + at on each segment (5.2.1).</source>
        <translation>制动时间为 Σ (v_start − v_end)j / aj，由各分段的 v = v0 + at（5.2.1）求得。</translation>
    </message>
    <message>
        <source>φ·k + i/100 = %1 × %2 + (%3)/100 = %4 ≤ 0, so the vehicle does not decelerate on this downhill grade (a = g·(φ·k + i/100) ≤ 0); to brake from v0 to v &lt; v0, φ·k + i/100 must be &gt; 0</source>
        <translation>φ·k + i/100 = %1 × %2 + (%3)/100 = %4 ≤ 0，车辆在此下坡上不减速（a = g·(φ·k + i/100) ≤ 0）；由 v0 制动至 v &lt; v0 时，φ·k + i/100 必须 &gt; 0</translation>
    </message>
    <message>
        <source>v = %1 km/h exceeds v0 = %2 km/h: braking only slows the vehicle; v must be ≤ v0 (0 for a stop)</source>
        <translation>v = %1 km/h 大于 v0 = %2 km/h：制动只能使车辆减速；v 必须 ≤ v0（停车为 0）</translation>
    </message>
    <message>
        <source>a = %1 m/s² ≤ 0: on this downhill grade the vehicle could not brake at all; the results hold only because v = v0 asks for no braking</source>
        <translation>a = %1 m/s² ≤ 0：车辆在此下坡上无法制动减速；结果成立仅因 v = v0，无需制动</translation>
    </message>
    <message>
        <source>speed before braking in m/s</source>
        <translation>制动前车速（m/s）</translation>
    </message>
    <message>
        <source>speed after braking in m/s</source>
        <translation>制动后车速（m/s）</translation>
    </message>
    <message>
        <source>Reaction, braking and stopping: time and distance</source>
        <translation>反应、制动与停车的时间和距离</translation>
    </message>
    <message>
        <source>a = g·(φk + i/100), t_b = (v0 − v)/a, s_b = (v0² − v²)/(2a), s_r = v0·t_r, s = s_r + s_b</source>
        <translation>a = g·(φk + i/100)，t_b = (v0 − v)/a，s_b = (v0² − v²)/(2a)，s_r = v0·t_r，s = s_r + s_b</translation>
    </message>
    <message>
        <source>speed before braking</source>
        <translation>制动前车速</translation>
    </message>
    <message>
        <source>speed at the onset of the reaction, e.g. the speed limit or the speed at the start of braking</source>
        <translation>反应开始时的车速，例如限速或制动前车速</translation>
    </message>
    <message>
        <source>speed after braking</source>
        <translation>制动后车速</translation>
    </message>
    <message>
        <source>speed at the end of braking: 0 for a stop; must be ≤ v0</source>
        <translation>制动结束时车速：停车为 0；必须 ≤ v0</translation>
    </message>
    <message>
        <source>sliding adhesion coefficient</source>
        <translation>滑动附着系数</translation>
    </message>
    <message>
        <source>reaction time</source>
        <translation>反应时间</translation>
    </message>
    <message>
        <source>time from the perception of the danger to the onset of braking, travelled at the constant speed v0</source>
        <translation>自察觉危险至开始制动的时间，期间以车速 v0 匀速行驶</translation>
    </message>
    <message>
        <source>deceleration</source>
        <translation>减速度</translation>
    </message>
    <message>
        <source>braking distance</source>
        <translation>制动距离</translation>
    </message>
    <message>
        <source>reaction distance</source>
        <translation>反应距离</translation>
    </message>
    <message>
        <source>total time (reaction and braking)</source>
        <translation>总时间（反应与制动）</translation>
    </message>
    <message>
        <source>stopping distance (reaction and braking)</source>
        <translation>停车距离（反应与制动）</translation>
    </message>
    <message>
        <source>First the reaction time t_r at the constant speed v0 (s_r = v0·t_r), then braking at the deceleration a = g·(φk + i/100) (5.2.2 with the grade) from v0 to v: t_b = (v0 − v)/a and s_b = (v0² − v²)/(2a) (5.2.1 with a taken as a deceleration, a &gt; 0).</source>
        <translation>先以车速 v0 匀速行驶反应时间 t_r（s_r = v0·t_r），再以减速度 a = g·(φk + i/100)（5.2.2，计入坡度）由 v0 制动至 v：t_b = (v0 − v)/a，s_b = (v0² − v²)/(2a)（5.2.1，a 取减速度，a &gt; 0）。</translation>
    </message>
    <message>
        <source>With v = 0 (a stop), s is the stopping distance from v0, e.g. at the speed limit, to compare with the distance to the point of impact.</source>
        <translation>v = 0（停车）时，s 为由 v0（例如限速）起的停车距离，可与至碰撞点的距离比较。</translation>
    </message>
    <message>
        <source>i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction.</source>
        <translation>i 为坡度，上坡取“+”号，下坡取“−”号（同表 A.1 序号 13）；以百分数输入，按小数计算。</translation>
    </message>
    <message>
        <source>calculation %1 takes its inputs through a chain of %2 calculations; at most %3 can be chained</source>
        <translation>计算 %1 经由 %2 个计算组成的链取得输入参数；最多只能串联 %3 个计算</translation>
    </message>
    <message>
        <source>the chain has %1 ranged inputs; at most %2 can be searched jointly (give some of them as single values)</source>
        <translation>该计算链有 %1 个以范围给出的输入参数；联合搜索最多只能处理 %2 个（请将其中一些改为单一数值）</translation>
    </message>
    <message>
        <source>the chain of calculations could not be run</source>
        <translation>无法运行该计算链</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui</name>
    <message>
        <source>Table %1 %2</source>
        <translation>表 %1 %2</translation>
    </message>
    <message>
        <source>about %1</source>
        <extracomment>Prefix of an approximate table value (the standard prints 约).</extracomment>
        <translation>约 %1</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table %1: %2: %3</source>
        <extracomment>Basis of a coefficient: %1 table id, %2 row and column, %3 the value or range.</extracomment>
        <translation>GB/T 33195-2016 表 %1：%2：%3</translation>
    </message>
    <message>
        <source>Erratum %1, %2: printed %3; used: %4</source>
        <extracomment>An erratum of a reference: %1 erratum id, %2 where, %3 what is printed, %4 what is used.</extracomment>
        <translation>勘误 %1，%2：原文为 %3；本软件采用：%4</translation>
    </message>
    <message>
        <source>modified from %1</source>
        <extracomment>The basis of a value taken from an Annex B cell and then changed: %1 the cell (&quot;GB/T 33195-2016 Table B.1: …&quot;).</extracomment>
        <translation>由 %1 修改</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::About</name>
    <message>
        <source>version %1 (git commit %2)</source>
        <translation>版本 %1（git 提交 %2）</translation>
    </message>
    <message>
        <source>&lt;h3&gt;CrashSpeed&lt;/h3&gt;&lt;p&gt;Reconstruction of vehicle speeds in road traffic accidents.&lt;/p&gt;&lt;p&gt;%1&lt;br&gt;Qt %2&lt;/p&gt;&lt;p&gt;&lt;b&gt;References&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;M. Batista, &lt;i&gt;A Simple Throw Model for Frontal Vehicle-Pedestrian Collisions&lt;/i&gt;, 2008 (Safety and Security in Traffic): the throw model and its five spreadsheets (Figs. 2, 3, 6, 7, 8), with the errata %3 applied.&lt;/li&gt;&lt;li&gt;GB/T 33195-2016 &lt;i&gt;道路交通事故车辆速度鉴定&lt;/i&gt; (Identification for the speed of vehicle involved in road traffic accident): Annex A Table A.1 (14 typical accident forms) and Annex B Tables B.1–B.5, with the errata %4 applied.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Results are computed by the CrashSpeed core; every number shown can be reproduced with &lt;tt&gt;crashspeed-cli eval&lt;/tt&gt;.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;CrashSpeed&lt;/h3&gt;&lt;p&gt;道路交通事故车辆速度鉴定计算软件。&lt;/p&gt;&lt;p&gt;%1&lt;br&gt;Qt %2&lt;/p&gt;&lt;p&gt;&lt;b&gt;参考文献&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;M. Batista，&lt;i&gt;A Simple Throw Model for Frontal Vehicle-Pedestrian Collisions&lt;/i&gt;，2008（Safety and Security in Traffic）：行人抛射模型及其五个计算表（图 2、3、6、7、8），已采用勘误 %3。&lt;/li&gt;&lt;li&gt;GB/T 33195-2016《道路交通事故车辆速度鉴定》：附录 A 表 A.1（14 种典型事故形态）及附录 B 表 B.1–B.5，已采用勘误 %4。&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;结果由 CrashSpeed 计算核心给出；界面上的每个数值均可用 &lt;tt&gt;crashspeed-cli eval&lt;/tt&gt; 复现。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexPanel</name>
    <message>
        <source>GB/T 33195-2016 Annex B (informative)</source>
        <translation>GB/T 33195-2016 附录 B（资料性附录）</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexPicker</name>
    <message>
        <source>GB/T 33195-2016 Annex B — %1</source>
        <translation>GB/T 33195-2016 附录 B — %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Choose the cell that fits the scene for %2; the input takes its range, and the cell is recorded as the value&apos;s basis.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;请选择与现场条件相符的 %2 取值单元格；输入项将采用该范围，所选单元格记录为该取值的依据。</translation>
    </message>
    <message>
        <source>&amp;Use this value</source>
        <translation>采用此值(&amp;U)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::AnnexTableView</name>
    <message>
        <source>Group</source>
        <translation>类别</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>条件</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::BasisDialog</name>
    <message>
        <source>&amp;Note on the measurement (optional):</source>
        <translation>测量说明（可选）(&amp;N)：</translation>
    </message>
    <message>
        <source>&amp;Basis:</source>
        <translation>取值依据(&amp;B)：</translation>
    </message>
    <message>
        <source>Basis of %1</source>
        <translation>%1 的取值依据</translation>
    </message>
    <message>
        <source>&amp;Not given</source>
        <translation>未注明(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Text (a document, a record, a reference)</source>
        <translation>文字说明（文件、记录或文献）(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Measured</source>
        <translation>实测(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Annex B: %1</source>
        <translation>附录 B(&amp;A)：%1</translation>
    </message>
    <message>
        <source>&amp;Annex B</source>
        <translation>附录 B(&amp;A)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Where does this value come from? The basis is saved with the case and printed in the report.</source>
        <translation>该取值从何而来？取值依据随案件保存，并打印在车速鉴定报告中。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseDocument</name>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>no file name given</source>
        <translation>未给出文件名</translation>
    </message>
    <message>
        <source>Add %1 to the case</source>
        <translation>将 %1 加入案件</translation>
    </message>
    <message>
        <source>Remove calculation %1 (%2)</source>
        <translation>删除计算 %1（%2）</translation>
    </message>
    <message>
        <source>Open calculation %1</source>
        <translation>打开计算 %1</translation>
    </message>
    <message>
        <source>Rename calculation %1</source>
        <translation>重命名计算 %1</translation>
    </message>
    <message>
        <source>Edit the case information</source>
        <translation>编辑案件信息</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>编辑 %1</translation>
    </message>
    <message>
        <source>Make %1 a range</source>
        <translation>将 %1 改为范围</translation>
    </message>
    <message>
        <source>Make %1 a single value</source>
        <translation>将 %1 改为单值</translation>
    </message>
    <message>
        <source>Choose %1</source>
        <translation>选择 %1</translation>
    </message>
    <message>
        <source>Take %1 from Annex B</source>
        <translation>从附录 B 选取 %1</translation>
    </message>
    <message>
        <source>Change the basis of %1</source>
        <translation>修改 %1 的取值依据</translation>
    </message>
    <message>
        <source>Reset the inputs of %1</source>
        <translation>恢复 %1 的默认输入</translation>
    </message>
    <message>
        <source>calculation %1, %2</source>
        <translation>计算 %1，%2</translation>
    </message>
    <message>
        <source>cannot create a recovery file in %1</source>
        <translation>无法在 %1 中创建恢复文件</translation>
    </message>
    <message>
        <source>Keep the uncertainty set-up of %1</source>
        <translation>保留 %1 的不确定度设置</translation>
    </message>
    <message>
        <source>Drop the uncertainty set-up of %1</source>
        <translation>取消保留 %1 的不确定度设置</translation>
    </message>
    <message>
        <source>Edit the uncertainty set-up of %1</source>
        <translation>编辑 %1 的不确定度设置</translation>
    </message>
    <message>
        <source>%1 (read-only)</source>
        <translation>%1（只读）</translation>
    </message>
    <message>
        <source>%1 was opened read-only, because another CrashSpeed has it open; save the case under another name</source>
        <translation>%1 以只读方式打开，因为另一个 CrashSpeed 已打开它；请以其他文件名保存案件</translation>
    </message>
    <message>
        <source>%1 is open in another CrashSpeed (process %2 on %3); save the case under another name</source>
        <translation>%1 已在另一个 CrashSpeed 中打开（%3 上的进程 %2）；请以其他文件名保存案件</translation>
    </message>
    <message>
        <source>Take %1 from calculation %2</source>
        <translation>%1 引用计算 %2 的结果</translation>
    </message>
    <message>
        <source>Unlink %1</source>
        <translation>取消 %1 的引用</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseFileController</name>
    <message>
        <source>Unsaved Changes</source>
        <translation>未保存的修改</translation>
    </message>
    <message>
        <source>The case “%1” has changes that are not saved.</source>
        <translation>案件“%1”有尚未保存的修改。</translation>
    </message>
    <message>
        <source>Save them before you go on?</source>
        <translation>是否先保存？</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Don&apos;t Save</source>
        <translation>不保存(&amp;D)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>New case.</source>
        <translation>已新建案件。</translation>
    </message>
    <message>
        <source>Open Case</source>
        <translation>打开案件</translation>
    </message>
    <message>
        <source>CrashSpeed cases (*.json);;All files (*)</source>
        <translation>CrashSpeed 案件 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The case file cannot be opened.

%1</source>
        <translation>无法打开案件文件。

%1</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>The case is open. Please note:

%1</source>
        <translation>案件已打开。请注意：

%1</translation>
    </message>
    <message>
        <source>“%1” is open in another CrashSpeed.</source>
        <translation>“%1”已在另一个 CrashSpeed 中打开。</translation>
    </message>
    <message>
        <source>It is held by %1 (process %2 on %3). If you both save it, one of you loses the other&apos;s changes.

Open it read-only to look at it, or open it anyway if that CrashSpeed is no longer in use.</source>
        <translation>它由 %1（%3 上的进程 %2）占用。如果双方都保存，其中一方的修改将丢失。

以只读方式打开以便查看；如果那个 CrashSpeed 已不再使用，也可以仍然打开。</translation>
    </message>
    <message>
        <source>CrashSpeed</source>
        <translation>CrashSpeed</translation>
    </message>
    <message>
        <source>this computer</source>
        <translation>本机</translation>
    </message>
    <message>
        <source>Open &amp;Read-Only</source>
        <translation>以只读方式打开(&amp;R)</translation>
    </message>
    <message>
        <source>Open &amp;Anyway</source>
        <translation>仍然打开(&amp;A)</translation>
    </message>
    <message>
        <source>Save Case</source>
        <translation>保存案件</translation>
    </message>
    <message>
        <source>“%1” was changed on the disk since you opened or last saved it.</source>
        <translation>自您打开或上次保存以来，“%1”已在磁盘上被修改。</translation>
    </message>
    <message>
        <source>Another program, or CrashSpeed on another computer or in another window, wrote it. Saving now replaces their changes with yours.

Save yours under another name, reload the file (your unsaved changes are then lost), or overwrite it.</source>
        <translation>另一个程序，或另一台计算机、另一个窗口中的 CrashSpeed 写入了它。现在保存将用您的修改替换其修改。

请以其他文件名保存您的修改、重新载入该文件（您未保存的修改将丢失），或覆盖它。</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>重新载入(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Overwrite</source>
        <translation>覆盖(&amp;O)</translation>
    </message>
    <message>
        <source>case</source>
        <translation>案件</translation>
    </message>
    <message>
        <source>Save Case As</source>
        <translation>案件另存为</translation>
    </message>
    <message>
        <source>CrashSpeed cases (*.json)</source>
        <translation>CrashSpeed 案件 (*.json)</translation>
    </message>
    <message>
        <source>Reloaded %1</source>
        <translation>已重新载入 %1</translation>
    </message>
    <message>
        <source>The case could not be saved.</source>
        <translation>无法保存案件。</translation>
    </message>
    <message>
        <source>Any file already there is unchanged. Your changes are still here, and in the recovery file %1 until they are saved; save them somewhere else with File ▸ Save As.</source>
        <translation>原有文件未被改动。您的修改仍在此处，并在保存之前保留在恢复文件 %1 中；请通过“文件 ▸ 另存为”保存到其他位置。</translation>
    </message>
    <message>
        <source>Any file already there is unchanged. Your changes are still here, but NOT in a recovery file (it cannot be written either): save them somewhere else with File ▸ Save As now.</source>
        <translation>原有文件未被改动。您的修改仍在此处，但不在恢复文件中（恢复文件也无法写入）：请立即通过“文件 ▸ 另存为”保存到其他位置。</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Saved %1. Invalid fields kept their last valid value: %2</source>
        <translation>已保存 %1。无效的输入框保留了其最近一次的有效值：%2</translation>
    </message>
    <message>
        <source>Case: %1
File: %2
Calculations: %3
Autosaved: %4</source>
        <translation>案件：%1
文件：%2
计算：%3
自动保存：%4</translation>
    </message>
    <message>
        <source>no case number</source>
        <translation>无案件编号</translation>
    </message>
    <message>
        <source>never saved</source>
        <translation>从未保存</translation>
    </message>
    <message>
        <source>The recovery file cannot be read: %1</source>
        <translation>无法读取恢复文件：%1</translation>
    </message>
    <message>
        <source>Restore Unsaved Case</source>
        <translation>恢复未保存的案件</translation>
    </message>
    <message>
        <source>CrashSpeed did not close normally last time. A case with unsaved changes was kept.</source>
        <translation>CrashSpeed 上次未正常关闭，保留了一个有未保存修改的案件。</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>恢复(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Delete It</source>
        <translation>删除(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Not Now</source>
        <translation>暂不处理(&amp;N)</translation>
    </message>
    <message>
        <source>The case was restored; save it to keep it.</source>
        <translation>案件已恢复；请保存以保留该案件。</translation>
    </message>
    <message>
        <source>The case has no calculations yet. Add the current panel&apos;s values with Case ▸ Add to Case.</source>
        <translation>案件中尚无计算。请用“案件 ▸ 加入案件”加入当前面板的取值。</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>导出车速鉴定报告</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <source>Making the report…</source>
        <translation>正在生成报告…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <source>The report was cancelled; nothing was written.</source>
        <translation>报告已取消，未写入任何内容。</translation>
    </message>
    <message>
        <source>The report could not be written.

%1</source>
        <translation>无法写入车速鉴定报告。

%1</translation>
    </message>
    <message numerus="yes">
        <source>Report written to %1 (%n page(s)).</source>
        <translation>
            <numerusform>车速鉴定报告已写入 %1（共 %n 页）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>The CSV file could not be written; any file already there is unchanged.

%1</source>
        <translation>无法写入 CSV 文件；原有文件未被改动。

%1</translation>
    </message>
    <message>
        <source>CSV written to %1</source>
        <translation>CSV 已写入 %1</translation>
    </message>
    <message>
        <source>The case&apos;s results were copied to the clipboard.</source>
        <translation>案件结果已复制到剪贴板。</translation>
    </message>
    <message>
        <source>Print Report</source>
        <translation>打印车速鉴定报告</translation>
    </message>
    <message>
        <source>The report could not be printed.

%1</source>
        <translation>无法打印车速鉴定报告。

%1</translation>
    </message>
    <message numerus="yes">
        <source>Report sent to the printer (%n page(s)).</source>
        <translation>
            <numerusform>车速鉴定报告已发送到打印机（共 %n 页）。</numerusform>
        </translation>
    </message>
    <message>
        <source>OpenDocument text, for a word processor (*.odt)</source>
        <translation>OpenDocument 文本，供文字处理软件编辑 (*.odt)</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… 另有 %n 项</numerusform>
        </translation>
    </message>
    <message>
        <source>Inputs without a basis (the report prints &quot;not given&quot;):</source>
        <translation>未注明取值依据的参数（报告中印为“未注明”）：</translation>
    </message>
    <message>
        <source>%1: the field holds text that is no value; the report uses the last valid value</source>
        <translation>%1：输入框中的文字不是有效数值，报告采用最后一个有效值</translation>
    </message>
    <message>
        <source>Calculations that are not current:</source>
        <translation>计算结果不是最新的计算：</translation>
    </message>
    <message>
        <source>The opinion is the draft from the results; Case Information changes or confirms it.</source>
        <translation>鉴定意见为根据计算结果拟定的草稿，可在“案件信息”中修改或确认。</translation>
    </message>
    <message>
        <source>Before the report is made, look at these:</source>
        <translation>生成报告前，请查看以下各项：</translation>
    </message>
    <message>
        <source>&amp;Go On</source>
        <translation>继续(&amp;G)</translation>
    </message>
    <message>
        <source>Go &amp;Back</source>
        <translation>返回(&amp;B)</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>报告已写入 %1</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseInfoDialog</name>
    <message>
        <source>Case &amp;number:</source>
        <translation>案件编号(&amp;N)：</translation>
    </message>
    <message>
        <source>&amp;Commissioning party:</source>
        <translation>委托方(&amp;C)：</translation>
    </message>
    <message>
        <source>Date of &amp;acceptance:</source>
        <translation>受理时间(&amp;A)：</translation>
    </message>
    <message>
        <source>&amp;Institution:</source>
        <translation>鉴定机构(&amp;I)：</translation>
    </message>
    <message>
        <source>&amp;Examiners:</source>
        <translation>鉴定人(&amp;E)：</translation>
    </message>
    <message>
        <source>Case &amp;summary:</source>
        <translation>简要案情(&amp;S)：</translation>
    </message>
    <message>
        <source>Examination &amp;materials:</source>
        <translation>检材(&amp;M)：</translation>
    </message>
    <message>
        <source>&amp;Vehicle technical data:</source>
        <translation>车辆相关技术参数(&amp;V)：</translation>
    </message>
    <message>
        <source>&amp;Damage:</source>
        <translation>损坏状况(&amp;D)：</translation>
    </message>
    <message>
        <source>&amp;Opinion:</source>
        <translation>鉴定意见(&amp;O)：</translation>
    </message>
    <message>
        <source>No&amp;tes:</source>
        <translation>备注(&amp;T)：</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>说明(&amp;D)：</translation>
    </message>
    <message>
        <source>This text is longer than %1 characters, the most a case file takes.</source>
        <translation>文字超过 %1 个字符，即案件文件允许的最大长度。</translation>
    </message>
    <message>
        <source>A case holds at most %1 attachments.</source>
        <translation>一个案件最多可有 %1 个附件。</translation>
    </message>
    <message>
        <source>%1 is larger than %2 MiB, the most an attachment may have.</source>
        <translation>%1 大于 %2 MiB，即单个附件允许的最大大小。</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>The scene diagram must be a PNG or JPEG image.</source>
        <translation>道路交通事故现场图必须为 PNG 或 JPEG 图像。</translation>
    </message>
    <message>
        <source>An attachment must be a PNG or JPEG image or a UTF-8 text file.</source>
        <translation>附件必须为 PNG 或 JPEG 图像，或 UTF-8 文本文件。</translation>
    </message>
    <message>
        <source>Road traffic accident scene diagram</source>
        <translation>道路交通事故现场图</translation>
    </message>
    <message>
        <source>Add the Scene Diagram</source>
        <translation>添加道路交通事故现场图</translation>
    </message>
    <message>
        <source>Add an Attachment</source>
        <translation>添加附件</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>图像 (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <source>Images and texts (*.png *.jpg *.jpeg *.txt)</source>
        <translation>图像和文本 (*.png *.jpg *.jpeg *.txt)</translation>
    </message>
    <message>
        <source>scene diagram</source>
        <translation>现场图</translation>
    </message>
    <message>
        <source>supplementary survey data</source>
        <translation>补充勘验信息数据</translation>
    </message>
    <message>
        <source>other</source>
        <translation>其他</translation>
    </message>
    <message>
        <source>No attachment. Add the road traffic accident scene diagram here.</source>
        <translation>尚无附件。请在此添加道路交通事故现场图。</translation>
    </message>
    <message>
        <source>Case Information</source>
        <translation>案件信息</translation>
    </message>
    <message>
        <source>&amp;Case</source>
        <translation>案件(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Facts</source>
        <translation>案情(&amp;F)</translation>
    </message>
    <message>
        <source>Attach&amp;ments</source>
        <translation>附件(&amp;M)</translation>
    </message>
    <message>
        <source>given</source>
        <translation>已填写</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Certificate number</source>
        <translation>执业证号</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Add Scene &amp;Diagram…</source>
        <translation>添加现场图(&amp;D)…</translation>
    </message>
    <message>
        <source>Add &amp;Other…</source>
        <translation>添加其他附件(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>删除(&amp;R)</translation>
    </message>
    <message>
        <source>%1 cannot be attached: %2.</source>
        <translation>无法附加 %1：%2。</translation>
    </message>
    <message>
        <source>Drafted from the results: the report prints this draft, following the results, until you change or confirm it.</source>
        <translation>根据计算结果拟定：在您修改或确认之前，报告印出此草稿，并随计算结果更新。</translation>
    </message>
    <message>
        <source>Confirmed: the case keeps this opinion as written.</source>
        <translation>已确认：案件按所写内容保存此鉴定意见。</translation>
    </message>
    <message>
        <source>Changed: the case keeps this opinion as written.</source>
        <translation>已修改：案件按所写内容保存此鉴定意见。</translation>
    </message>
    <message>
        <source>Con&amp;firm</source>
        <translation>确认(&amp;F)</translation>
    </message>
    <message>
        <source>Keep the drafted opinion as written, whatever the results become</source>
        <translation>按所写内容保存拟定的鉴定意见，不再随计算结果变化</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseLinks</name>
    <message>
        <source>Calculation %1 (%2)</source>
        <translation>计算 %1（%2）</translation>
    </message>
    <message>
        <source>= %1 of calculation %2</source>
        <translation>取自计算 %2 的 %1</translation>
    </message>
    <message>
        <source>Follows %1 of calculation %2, with its band; “Unlink” to type a value instead.</source>
        <translation>随计算 %2 的 %1 及其范围变化；如需输入数值，请先“取消引用”。</translation>
    </message>
    <message>
        <source>%1 takes %2 from calculation %3</source>
        <translation>%1 的 %2 取自计算 %3</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CaseView</name>
    <message>
        <source>no result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>no case number</source>
        <translation>无案件编号</translation>
    </message>
    <message>
        <source>Open in its panel: edits of the panel change this calculation.</source>
        <translation>在其面板中打开：在面板中的编辑将修改此项计算。</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>打开(&amp;O)</translation>
    </message>
    <message>
        <source>Show this calculation in its form&apos;s panel, where its edits go</source>
        <translation>在对应形态的面板中显示此项计算，编辑将作用于该计算</translation>
    </message>
    <message>
        <source>Store the current panel&apos;s values as a new calculation of the case</source>
        <translation>将当前面板的取值保存为案件的一项新计算</translation>
    </message>
    <message>
        <source>La&amp;bel and Notes…</source>
        <translation>标签与说明(&amp;B)…</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>删除(&amp;M)</translation>
    </message>
    <message>
        <source>Case &amp;Information…</source>
        <translation>案件信息(&amp;I)…</translation>
    </message>
    <message>
        <source>Case number, commissioning party, examiners, summary, damage, the scene diagram…</source>
        <translation>案件编号、委托方、鉴定人、简要案情、损坏状况、道路交通事故现场图…</translation>
    </message>
    <message>
        <source>Calculation and main result</source>
        <translation>计算及主要结果</translation>
    </message>
    <message>
        <source>No calculations yet. “Add to Case” in a form&apos;s panel stores its values here; the case file saves them with their bases.</source>
        <translation>尚无计算。在形态面板中点击“加入案件”，即可将其取值保存到此处；案件文件连同取值依据一并保存。</translation>
    </message>
    <message>
        <source>not current: an input is invalid</source>
        <translation>非当前结果：有参数取值无效</translation>
    </message>
    <message>
        <source>Calculations of the case</source>
        <translation>案件的各项计算</translation>
    </message>
    <message>
        <source>A&amp;dd Current Panel</source>
        <translation>添加当前面板(&amp;D)</translation>
    </message>
    <message>
        <source>Takes %1 from %2 of calculation %3</source>
        <translation>%1 取自计算 %3 的 %2</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::CdfChart</name>
    <message>
        <source>Cumulative distribution (no run yet)</source>
        <translation>累积分布（尚未运行）</translation>
    </message>
    <message>
        <source>Cumulative distribution of %1</source>
        <translation>%1 的累积分布</translation>
    </message>
    <message>
        <source>samples at or below (%)</source>
        <translation>不大于该值的样本占比 (%)</translation>
    </message>
    <message>
        <source>cumulative share (from the histogram)</source>
        <translation>累积占比（据直方图）</translation>
    </message>
    <message>
        <source>percentiles (from the samples)</source>
        <translation>百分位数（据样本）</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ChartTabs</name>
    <message>
        <source>Result against input</source>
        <translation>结果随输入变化</translation>
    </message>
    <message>
        <source>Grade factor (Fig. 4)</source>
        <translation>坡度系数（图 4）</translation>
    </message>
    <message>
        <source>Launch angle factor (Fig. 5)</source>
        <translation>抛射角系数（图 5）</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>运动轨迹</translation>
    </message>
    <message>
        <source>Calculation steps</source>
        <translation>计算步骤</translation>
    </message>
    <message>
        <source>Uncertainty</source>
        <translation>不确定度</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::DerivationView</name>
    <message>
        <source>Copy Derivation as LaTeX</source>
        <translation>复制推论过程（LaTeX）</translation>
    </message>
    <message>
        <source>Copy Derivation as Text</source>
        <translation>复制推论过程（文本）</translation>
    </message>
    <message>
        <source>Copy every step of this calculation as LaTeX (an align* environment)</source>
        <translation>以 LaTeX 复制本计算的全部步骤（align* 环境）</translation>
    </message>
    <message>
        <source>Copy every step of this calculation as plain text</source>
        <translation>以纯文本复制本计算的全部步骤</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ErrataDemos</name>
    <message>
        <source>as printed</source>
        <translation>按原文</translation>
    </message>
    <message>
        <source>CrashSpeed</source>
        <translation>CrashSpeed</translation>
    </message>
    <message>
        <source>check</source>
        <translation>校核</translation>
    </message>
    <message>
        <source>the paper prints</source>
        <translation>文献所载</translation>
    </message>
    <message>
        <source>%1 (the defaults of “%2”): %3</source>
        <translation>%1（“%2”的默认值）：%3</translation>
    </message>
    <message>
        <source>Fig. 2&apos;s data</source>
        <translation>图 2 的数据</translation>
    </message>
    <message>
        <source>s1 with “+” (eq. (10) as printed)</source>
        <translation>s1 取“+”号（按原文式 (10)）</translation>
    </message>
    <message>
        <source>s1 with “−” (as eq. (8) gives)</source>
        <translation>s1 取“−”号（与式 (8) 一致）</translation>
    </message>
    <message>
        <source>s1 in Fig. 2</source>
        <translation>图 2 中的 s1</translation>
    </message>
    <message>
        <source>vy in Fig. 2</source>
        <translation>图 2 中的 vy</translation>
    </message>
    <message>
        <source>vy = v0 sinθ − g cosα t1</source>
        <translation>vy = v0 sinθ − g cosα t1</translation>
    </message>
    <message>
        <source>vy in m/s</source>
        <translation>vy，单位 m/s</translation>
    </message>
    <message>
        <source>v_x+ = vx + μ·vy with this vy</source>
        <translation>v_x+ = vx + μ·vy，取上述 vy</translation>
    </message>
    <message>
        <source>v_x+ = vx + μ·vy with Fig. 2&apos;s vy</source>
        <translation>v_x+ = vx + μ·vy，取图 2 的 vy</translation>
    </message>
    <message>
        <source>v_x+ in Fig. 2</source>
        <translation>图 2 中的 v_x+</translation>
    </message>
    <message>
        <source>sP with g = 9.81 m/s² (the spreadsheets)</source>
        <translation>g = 9.81 m/s² 时的 sP（文献计算表所用）</translation>
    </message>
    <message>
        <source>sP with g = 9.8 m/s² (§2.1)</source>
        <translation>g = 9.8 m/s² 时的 sP（§2.1）</translation>
    </message>
    <message>
        <source>sP in Fig. 2</source>
        <translation>图 2 中的 sP</translation>
    </message>
    <message>
        <source>Fig. 7&apos;s data</source>
        <translation>图 7 的数据</translation>
    </message>
    <message>
        <source>tanθ, the root of (39) used</source>
        <translation>tanθ，所采用的式 (39) 的根</translation>
    </message>
    <message>
        <source>corrected (38): right side / left side at that θ</source>
        <translation>修正后的式 (38)：该 θ 下的右边 / 左边</translation>
    </message>
    <message>
        <source>printed (38): right side / left side at that θ</source>
        <translation>原文式 (38)：该 θ 下的右边 / 左边</translation>
    </message>
    <message>
        <source>Fig. 8&apos;s data</source>
        <translation>图 8 的数据</translation>
    </message>
    <message>
        <source>a%1 of the quartic</source>
        <translation>四次方程系数 a%1</translation>
    </message>
    <message>
        <source>its smallest positive root μ</source>
        <translation>其最小正根 μ</translation>
    </message>
    <message>
        <source>vc0 max, eq. (30) with the quartic&apos;s μ</source>
        <translation>vc0 最大值，式 (30)，取四次方程的 μ</translation>
    </message>
    <message>
        <source>the same in m/s</source>
        <translation>同上，单位 m/s</translation>
    </message>
    <message>
        <source>Fig. 8&apos;s row labelled a launch speed</source>
        <translation>图 8 中标注为抛射速度的行</translation>
    </message>
    <message>
        <source>Fig. 3&apos;s data</source>
        <translation>图 3 的数据</translation>
    </message>
    <message>
        <source>f_μ, eq. (55) as printed</source>
        <translation>f_μ，原文式 (55)</translation>
    </message>
    <message>
        <source>f_μ, eq. (55) corrected</source>
        <translation>f_μ，修正后的式 (55)</translation>
    </message>
    <message>
        <source>f_μ = (μ/v_P0)·∂v_P0/∂μ, central difference of eq. (21)</source>
        <translation>f_μ = (μ/v_P0)·∂v_P0/∂μ，对式 (21) 作中心差分</translation>
    </message>
    <message>
        <source>f_μ in Fig. 3</source>
        <translation>图 3 中的 f_μ</translation>
    </message>
    <message>
        <source>c_v</source>
        <translation>c_v</translation>
    </message>
    <message>
        <source>vc0 min</source>
        <translation>vc0 最小值</translation>
    </message>
    <message>
        <source>vc0 max</source>
        <translation>vc0 最大值</translation>
    </message>
    <message>
        <source>c_v in Fig. 3</source>
        <translation>图 3 中的 c_v</translation>
    </message>
    <message>
        <source>vc0 min in Fig. 3</source>
        <translation>图 3 中的 vc0 最小值</translation>
    </message>
    <message>
        <source>vc0 max in Fig. 3</source>
        <translation>图 3 中的 vc0 最大值</translation>
    </message>
    <message>
        <source>c_v = √Σ(f_k c_k)²</source>
        <translation>c_v = √Σ(f_k c_k)²</translation>
    </message>
    <message>
        <source>with the trailing “/ f” (f = v_P0 in m/s)</source>
        <translation>带末尾的“/ f”（f = v_P0，单位 m/s）</translation>
    </message>
    <message>
        <source>v_P0, eq. (23) as transcribed</source>
        <translation>v_P0，式 (23)（据转录本）</translation>
    </message>
    <message>
        <source>v_P0, eq. (21)</source>
        <translation>v_P0，式 (21)</translation>
    </message>
    <message>
        <source>v0 in Fig. 3</source>
        <translation>图 3 中的 v0</translation>
    </message>
    <message>
        <source>%1, every printed value</source>
        <translation>%1，所载全部数值</translation>
    </message>
    <message>
        <source>largest |computed − printed| with the caption as printed</source>
        <translation>最大 |计算值 − 原文值|，按原文标题的参数</translation>
    </message>
    <message>
        <source>largest |computed − printed| with CrashSpeed&apos;s parameters</source>
        <translation>最大 |计算值 − 原文值|，按 CrashSpeed 的参数</translation>
    </message>
    <message>
        <source>%1, row %2</source>
        <translation>%1，第 %2 行</translation>
    </message>
    <message>
        <source>%1 in Table 8</source>
        <translation>表 8 中的 %1</translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation>%1 计算值</translation>
    </message>
    <message>
        <source>the defaults of “%1”: %2</source>
        <translation>“%1”的默认值：%2</translation>
    </message>
    <message>
        <source>v1, printed reading √(2gμp)</source>
        <translation>v1，原文公式 √(2gμp)</translation>
    </message>
    <message>
        <source>v1, consistent reading √(2g)·μp</source>
        <translation>v1，修正公式 √(2g)·μp</translation>
    </message>
    <message>
        <source>v2, printed reading</source>
        <translation>v2，原文公式</translation>
    </message>
    <message>
        <source>v2, consistent reading</source>
        <translation>v2，修正公式</translation>
    </message>
    <message>
        <source>printed / consistent rider term = 1/√μp</source>
        <translation>骑车人项之比 原文公式 / 修正公式 = 1/√μp</translation>
    </message>
    <message>
        <source>v, printed reading</source>
        <translation>v，原文公式</translation>
    </message>
    <message>
        <source>v, consistent reading</source>
        <translation>v，修正公式</translation>
    </message>
    <message>
        <source>v, printed reading, computed in cm and converted</source>
        <translation>v，原文公式，以 cm 计算后换算</translation>
    </message>
    <message>
        <source>v, consistent reading, computed in cm and converted</source>
        <translation>v，修正公式，以 cm 计算后换算</translation>
    </message>
    <message>
        <source>g = 9.8 m/s², the standard&apos;s value</source>
        <translation>g = 9.8 m/s²（标准取值）</translation>
    </message>
    <message>
        <source>3.6·√g</source>
        <translation>3.6·√g</translation>
    </message>
    <message>
        <source>the constant of row 14</source>
        <translation>序号 14 的常数</translation>
    </message>
    <message>
        <source>v_x+ after landing at that root, eq. (12)</source>
        <translation>该根落地后的 v_x+，式 (12)</translation>
    </message>
    <message>
        <source>sP from Fig. 2&apos;s analysis at that root</source>
        <translation>该根经图 2 分析得到的 sP</translation>
    </message>
    <message>
        <source>tanθ, the other root of (39) (a solution, as the paper implies)</source>
        <translation>tanθ，式 (39) 的另一个根（论文暗示其也是解）</translation>
    </message>
    <message>
        <source>v_x+ after landing at the other root: the pedestrian would stop</source>
        <translation>另一个根落地后的 v_x+：行人会停止</translation>
    </message>
    <message>
        <source>sP from Fig. 2&apos;s analysis at the other root</source>
        <translation>另一个根经图 2 分析得到的 sP</translation>
    </message>
    <message>
        <source>sP in Fig. 7</source>
        <translation>图 7 中的 sP</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ErrataView</name>
    <message>
        <source>Printed:</source>
        <translation>原文：</translation>
    </message>
    <message>
        <source>Applied:</source>
        <translation>采用：</translation>
    </message>
    <message>
        <source>Applied in: %1</source>
        <translation>应用于：%1</translation>
    </message>
    <message>
        <source>Computed now by CrashSpeed&apos;s core for %1:</source>
        <translation>CrashSpeed 计算核心即时计算，依据%1：</translation>
    </message>
    <message>
        <source>Errata of the references</source>
        <translation>参考文献勘误</translation>
    </message>
    <message>
        <source>Every correction CrashSpeed applies to Batista (2008) and to GB/T 33195-2016, with the printed and the applied formula. The numbers are computed now, by the same functions the forms use: red is what the printed formula gives, green what CrashSpeed uses, blue an independent check, grey what the paper prints.</source>
        <translation>CrashSpeed 对 Batista (2008) 和 GB/T 33195-2016 所作的全部修正，列出原文公式与采用的公式。数值均由各计算形态所用的同一函数即时计算：红色为原文公式所得，绿色为 CrashSpeed 采用的值，蓝色为独立校核，灰色为文献所载的值。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FactorChart</name>
    <message>
        <source>current case</source>
        <translation>当前工况</translation>
    </message>
    <message>
        <source>current %1 = %2</source>
        <translation>当前 %1 = %2</translation>
    </message>
    <message>
        <source>current %1</source>
        <translation>当前 %1</translation>
    </message>
    <message>
        <source>Grade factor %1(μ, p), eq. (26), Batista (2008) Fig. 4</source>
        <extracomment>%1 is the symbol u_α with its subscript.</extracomment>
        <translation>坡度系数 %1(μ, p)，式 (26)，Batista (2008) 图 4</translation>
    </message>
    <message>
        <source>road grade %1 (%)</source>
        <translation>道路坡度 %1（%）</translation>
    </message>
    <message>
        <source>Launch angle factor %1(μ, θ), eq. (28), Batista (2008) Fig. 5</source>
        <extracomment>%1 is the symbol u_θ with its subscript.</extracomment>
        <translation>抛射角系数 %1(μ, θ)，式 (28)，Batista (2008) 图 5</translation>
    </message>
    <message>
        <source>launch angle %1 (°)</source>
        <translation>抛射角 %1（°）</translation>
    </message>
    <message>
        <source>critical angle %1 = %2°</source>
        <translation>临界抛射角 %1 = %2°</translation>
    </message>
    <message>
        <source>critical angle %1 (none for μ ≥ 1)</source>
        <translation>临界抛射角 %1（μ ≥ 1 时不存在）</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormModel</name>
    <message>
        <source>%1 is empty: enter a number, allowed %2.</source>
        <translation>%1 为空：请输入数值，允许范围 %2。</translation>
    </message>
    <message>
        <source>%1: “%2” has more than one separator. Write one decimal separator (“.” or “,”) and no thousands separators.</source>
        <translation>%1：“%2”含有多个分隔符。请只写一个小数点（“.”或“,”），不要使用千位分隔符。</translation>
    </message>
    <message>
        <source>%1 = %2 is outside the allowed range %3.</source>
        <translation>%1 = %2 超出允许范围 %3。</translation>
    </message>
    <message>
        <source>%1: the range is inverted; the minimum %2 must not exceed the maximum %3.</source>
        <translation>%1：范围上下限颠倒；最小值 %2 不得大于最大值 %3。</translation>
    </message>
    <message>
        <source>Results are not current: %1</source>
        <translation>结果不是当前输入的结果：%1</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>无结果：%1</translation>
    </message>
    <message>
        <source>%1: “%2” is not a number. Allowed: %3; the decimal separator may be “.” or “,”; a range is written LO..HI, LO~HI or LO–HI.</source>
        <translation>%1：“%2”不是数值。允许范围：%3；小数点可用“.”或“,”；取值范围写作 下限..上限、下限~上限 或 下限–上限。</translation>
    </message>
    <message>
        <source>%1: the range “%2” lacks an end: write both, as LO..HI, LO~HI or LO–HI (allowed %3).</source>
        <translation>%1：取值范围“%2”缺少一端：请写出下限和上限，如 下限..上限、下限~上限 或 下限–上限（允许范围 %3）。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormPanel</name>
    <message>
        <source>Results are current, with bands over the ranges.</source>
        <translation>结果为当前输入的结果，并给出各范围内的取值区间。</translation>
    </message>
    <message>
        <source>Results are current.</source>
        <translation>结果为当前输入的结果。</translation>
    </message>
    <message>
        <source>Formula:</source>
        <translation>计算公式：</translation>
    </message>
    <message>
        <source>INPUT</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>Not in the case: these values are not saved until you add them to the case.</source>
        <translation>未加入案件：这些取值在加入案件之前不会保存。</translation>
    </message>
    <message>
        <source>Add as New Calculation</source>
        <translation>作为新计算加入</translation>
    </message>
    <message>
        <source>Add to Case</source>
        <translation>加入案件</translation>
    </message>
    <message>
        <source>Store these values as another calculation of the case, and edit that one</source>
        <translation>将这些取值保存为案件的另一项计算，并编辑该项计算</translation>
    </message>
    <message>
        <source>Store these values as a calculation of the case</source>
        <translation>将这些取值保存为案件的一项计算</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::FormulaView</name>
    <message>
        <source>Copy as LaTeX</source>
        <translation>复制为 LaTeX</translation>
    </message>
    <message>
        <source>Copy as text</source>
        <translation>复制为文本</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::Help</name>
    <message>
        <source>Table %1</source>
        <translation>表 %1</translation>
    </message>
    <message>
        <source>Symbol</source>
        <translation>符号</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Allowed values</source>
        <translation>允许取值</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>默认值</translation>
    </message>
    <message>
        <source>Values from</source>
        <translation>参考值表</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Formulas</source>
        <translation>计算公式</translation>
    </message>
    <message>
        <source>For the default inputs (a choice of another option takes its own branch, as the formula in words below says):</source>
        <translation>按默认输入给出（选择其他选项时采用相应的公式，见下面的文字公式）：</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>注</translation>
    </message>
    <message>
        <source>Errata applied</source>
        <translation>采用的勘误</translation>
    </message>
    <message>
        <source>In the panel</source>
        <translation>面板中</translation>
    </message>
    <message>
        <source>Opening and starting a case</source>
        <translation>新建与打开案件</translation>
    </message>
    <message>
        <source>Entering inputs</source>
        <translation>输入参数</translation>
    </message>
    <message>
        <source>Ranges of values</source>
        <translation>取值范围</translation>
    </message>
    <message>
        <source>Bases from Annex B</source>
        <translation>附录 B 的取值依据</translation>
    </message>
    <message>
        <source>Uncertainty</source>
        <translation>不确定度</translation>
    </message>
    <message>
        <source>The speed identification report</source>
        <translation>车速鉴定报告</translation>
    </message>
    <message>
        <source>Exports and copies</source>
        <translation>导出与复制</translation>
    </message>
    <message>
        <source>The Annex B tables</source>
        <translation>附录 B 的表格</translation>
    </message>
    <message>
        <source>Teaching and verification</source>
        <translation>教学与验证</translation>
    </message>
    <message>
        <source>Pedestrian throw (Batista 2008)</source>
        <translation>行人抛距（Batista 2008）</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Table A.1: typical accident forms</source>
        <translation>GB/T 33195-2016 表 A.1：典型事故形态</translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation>用户指南</translation>
    </message>
    <message>
        <source>How to work a case</source>
        <translation>案件鉴定的操作步骤</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>来源：%1</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>输入参数</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>计算结果</translation>
    </message>
    <message>
        <source>Read from the program&apos;s own commands: what the menus show is what the keys do.</source>
        <translation>取自程序本身的命令：菜单中所列即为各键的作用。</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>命令</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>按键</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::HelpWindow</name>
    <message>
        <source>CrashSpeed User Guide — %1</source>
        <translation>CrashSpeed 用户指南 — %1</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>后退</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>前进</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>目录</translation>
    </message>
    <message>
        <source>Contents of the user guide</source>
        <translation>用户指南目录</translation>
    </message>
    <message>
        <source>User guide page</source>
        <translation>用户指南页面</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::HistogramChart</name>
    <message>
        <source>%1th</source>
        <extracomment>An ordinal percentile, e.g. &quot;5th&quot; or &quot;97.5th&quot; percentile.</extracomment>
        <translation>第 %1</translation>
    </message>
    <message>
        <source>Histogram (no run yet)</source>
        <translation>直方图（尚未运行）</translation>
    </message>
    <message>
        <source>Histogram of %1</source>
        <translation>%1 的直方图</translation>
    </message>
    <message>
        <source>share of the samples (%)</source>
        <translation>样本占比 (%)</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>mean %1</source>
        <translation>均值 %1</translation>
    </message>
    <message>
        <source>P%1 %2</source>
        <translation>P%1 %2</translation>
    </message>
    <message>
        <source>%1st</source>
        <extracomment>An ordinal percentile ending in 1 (not 11), e.g. &quot;1st&quot; or &quot;91st&quot; percentile.</extracomment>
        <translation>第 %1</translation>
    </message>
    <message>
        <source>%1nd</source>
        <extracomment>An ordinal percentile ending in 2 (not 12), e.g. &quot;2nd&quot; percentile.</extracomment>
        <translation>第 %1</translation>
    </message>
    <message>
        <source>%1rd</source>
        <extracomment>An ordinal percentile ending in 3 (not 13), e.g. &quot;3rd&quot; percentile.</extracomment>
        <translation>第 %1</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::InputRow</name>
    <message>
        <source>Allowed: %1</source>
        <translation>允许范围：%1</translation>
    </message>
    <message>
        <source>Default: %1</source>
        <translation>默认值：%1</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>来源：%1</translation>
    </message>
    <message>
        <source>Reference values: GB/T 33195-2016 Table %1</source>
        <translation>参考值：GB/T 33195-2016 表 %1</translation>
    </message>
    <message>
        <source>Parameter id: %1</source>
        <translation>参数标识：%1</translation>
    </message>
    <message>
        <source>Basis: %1</source>
        <translation>取值依据：%1</translation>
    </message>
    <message>
        <source>%1, minimum</source>
        <translation>%1，最小值</translation>
    </message>
    <message>
        <source>%1, maximum</source>
        <translation>%1，最大值</translation>
    </message>
    <message>
        <source>min</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <source>measured: %1</source>
        <translation>实测：%1</translation>
    </message>
    <message>
        <source>Basis of %1</source>
        <translation>%1 的取值依据</translation>
    </message>
    <message>
        <source>Record where the value of %1 comes from: a text, a measurement, or the Annex B cell (%2)</source>
        <translation>记录 %1 的取值来源：文字说明、实测，或附录 B 的单元格（%2）</translation>
    </message>
    <message>
        <source>Range of %1</source>
        <translation>%1 的范围</translation>
    </message>
    <message>
        <source>Enter %1 as a range (minimum and maximum); the results then show their band (%2).</source>
        <translation>以范围（最小值与最大值）输入 %1；结果随之给出取值区间（%2）。</translation>
    </message>
    <message>
        <source>%1 from Table %2</source>
        <translation>从表 %2 选取 %1</translation>
    </message>
    <message>
        <source>Choose %1 from GB/T 33195-2016 Table %2 (%3)</source>
        <translation>从 GB/T 33195-2016 表 %2 选取 %1（%3）</translation>
    </message>
    <message>
        <source>&amp;Take from Calculation…</source>
        <translation>引用其他计算的结果(&amp;T)…</translation>
    </message>
    <message>
        <source>Take %1 from an output of another calculation of the case (%2)</source>
        <translation>%1 引用本案其他计算的输出结果（%2）</translation>
    </message>
    <message>
        <source>&amp;Unlink</source>
        <translation>取消引用(&amp;U)</translation>
    </message>
    <message>
        <source>Keep the current value of %1 as a typed value (its band as a range)</source>
        <translation>将 %1 的当前值保留为输入值（其范围保留为取值范围）</translation>
    </message>
    <message>
        <source>Take %1 from a calculation or unlink it</source>
        <translation>%1：引用其他计算的结果或取消引用</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::LinkDialog</name>
    <message>
        <source>Take from Calculation</source>
        <translation>引用其他计算的结果</translation>
    </message>
    <message>
        <source>Outputs %1 may take</source>
        <translation>%1 可引用的输出结果</translation>
    </message>
    <message>
        <source>No other calculation of the case gives an output in %1 that %2 may take (an output of another unit, or of a calculation that takes inputs from this one, would not do).</source>
        <translation>本案没有其他计算给出 %2 可引用的、单位为 %1 的输出结果（单位不同的输出，或引用本计算结果的计算，均不可引用）。</translation>
    </message>
    <message>
        <source>this unit</source>
        <translation>该单位</translation>
    </message>
    <message>
        <source>%1 takes the value and band of the output chosen, and follows it when it changes:</source>
        <translation>%1 取所选输出结果的数值及其范围，并随其变化：</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation>工具栏</translation>
    </message>
    <message>
        <source>Save the current panel as a PNG image</source>
        <translation>将当前面板保存为 PNG 图像</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>Quit CrashSpeed</source>
        <translation>退出 CrashSpeed</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>剪切(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>复制(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>粘贴(&amp;P)</translation>
    </message>
    <message>
        <source>Copy the inputs, results, bands and warnings of this panel as text</source>
        <translation>以文本形式复制本面板的输入、结果、取值区间和警告</translation>
    </message>
    <message>
        <source>Reset &amp;Inputs</source>
        <translation>恢复默认输入(&amp;I)</translation>
    </message>
    <message>
        <source>Set every input of this panel back to its default value</source>
        <translation>将本面板的全部输入恢复为默认值</translation>
    </message>
    <message>
        <source>&amp;Navigator</source>
        <translation>导航栏(&amp;N)</translation>
    </message>
    <message>
        <source>Show or hide the list of forms and tables</source>
        <translation>显示或隐藏事故形态与参考表列表</translation>
    </message>
    <message>
        <source>Move the keyboard focus to the navigator</source>
        <translation>将键盘焦点移到导航栏</translation>
    </message>
    <message>
        <source>Ne&amp;xt Form</source>
        <translation>下一项(&amp;X)</translation>
    </message>
    <message>
        <source>Show the next form or table</source>
        <translation>显示下一个计算形态或参考表</translation>
    </message>
    <message>
        <source>Show the previous form or table</source>
        <translation>显示上一个计算形态或参考表</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <source>Larger text, fields and charts (for a projector)</source>
        <translation>放大文字、输入框和图表（用于投影）</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>缩小(&amp;O)</translation>
    </message>
    <message>
        <source>Smaller text, fields and charts</source>
        <translation>缩小文字、输入框和图表</translation>
    </message>
    <message>
        <source>&amp;Actual Size</source>
        <translation>实际大小(&amp;A)</translation>
    </message>
    <message>
        <source>Reset the presentation zoom</source>
        <translation>恢复演示缩放比例</translation>
    </message>
    <message>
        <source>&amp;Full Screen</source>
        <translation>全屏(&amp;F)</translation>
    </message>
    <message>
        <source>Use the whole screen (for a projector)</source>
        <translation>占满整个屏幕（用于投影）</translation>
    </message>
    <message>
        <source>&amp;About CrashSpeed</source>
        <translation>关于 CrashSpeed(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Toolbar</source>
        <translation>工具栏(&amp;T)</translation>
    </message>
    <message>
        <source>Zoom %1 %</source>
        <translation>缩放 %1 %</translation>
    </message>
    <message>
        <source>Presentation zoom: Ctrl+Plus, Ctrl+Minus, Ctrl+0</source>
        <translation>演示缩放：Ctrl+加号、Ctrl+减号、Ctrl+0</translation>
    </message>
    <message>
        <source>Results current</source>
        <translation>结果为当前结果</translation>
    </message>
    <message>
        <source>Results not current</source>
        <translation>结果不是当前结果</translation>
    </message>
    <message>
        <source>Results copied to the clipboard.</source>
        <translation>结果已复制到剪贴板。</translation>
    </message>
    <message>
        <source>Save Panel Image</source>
        <translation>保存面板图像</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>About CrashSpeed</source>
        <translation>关于 CrashSpeed</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>撤销“%1”(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>重做“%1”(&amp;R)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Case</source>
        <translation>案件(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;New Case</source>
        <translation>新建案件(&amp;N)</translation>
    </message>
    <message>
        <source>Start a new, empty case</source>
        <translation>新建一个空白案件</translation>
    </message>
    <message>
        <source>&amp;Open Case…</source>
        <translation>打开案件(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a case file</source>
        <translation>打开案件文件</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save the case</source>
        <translation>保存案件</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>Save the case under another name</source>
        <translation>以其他文件名保存案件</translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation>导出 CSV(&amp;C)…</translation>
    </message>
    <message>
        <source>Write the inputs and results of every calculation as CSV (Excel, WPS)</source>
        <translation>将各项计算的输入与结果导出为 CSV（Excel、WPS）</translation>
    </message>
    <message>
        <source>&amp;Print Report…</source>
        <translation>打印车速鉴定报告(&amp;P)…</translation>
    </message>
    <message>
        <source>Print the speed identification report of the case</source>
        <translation>打印案件的车速鉴定报告</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>清除列表(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Add to Case</source>
        <translation>加入案件(&amp;A)</translation>
    </message>
    <message>
        <source>Store the current panel&apos;s values as a new calculation of the case</source>
        <translation>将当前面板的取值保存为案件的一项新计算</translation>
    </message>
    <message>
        <source>&amp;Open Calculation</source>
        <translation>打开计算(&amp;O)</translation>
    </message>
    <message>
        <source>Show the calculation selected in the case view in its panel</source>
        <translation>在面板中显示案件视图中选定的计算</translation>
    </message>
    <message>
        <source>&amp;Label and Notes…</source>
        <translation>标签与说明(&amp;L)…</translation>
    </message>
    <message>
        <source>The label and notes of the selected calculation</source>
        <translation>选定计算的标签与说明</translation>
    </message>
    <message>
        <source>&amp;Remove Calculation</source>
        <translation>删除计算(&amp;R)</translation>
    </message>
    <message>
        <source>Remove the selected calculation from the case</source>
        <translation>从案件中删除选定的计算</translation>
    </message>
    <message>
        <source>Case &amp;Information…</source>
        <translation>案件信息(&amp;I)…</translation>
    </message>
    <message>
        <source>Case number, commissioning party, examiners, facts and the scene diagram</source>
        <translation>案件编号、委托方、鉴定人、案情及道路交通事故现场图</translation>
    </message>
    <message>
        <source>&amp;Copy Case Results</source>
        <translation>复制案件结果(&amp;C)</translation>
    </message>
    <message>
        <source>Copy the results of every calculation of the case as text</source>
        <translation>以文本形式复制案件中各项计算的结果</translation>
    </message>
    <message>
        <source>&amp;Case View</source>
        <translation>案件视图(&amp;C)</translation>
    </message>
    <message>
        <source>Show or hide the case&apos;s calculations</source>
        <translation>显示或隐藏案件的计算列表</translation>
    </message>
    <message>
        <source>Save Panel &amp;Image…</source>
        <translation>保存面板图像(&amp;I)…</translation>
    </message>
    <message>
        <source>Undo the last edit (values, ranges, choices, bases, the case)</source>
        <translation>撤销上一次编辑（取值、范围、选项、取值依据、案件）</translation>
    </message>
    <message>
        <source>Redo the last undone edit</source>
        <translation>重做上一次撤销的编辑</translation>
    </message>
    <message>
        <source>New</source>
        <translation>新建</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <source>Add to Case</source>
        <translation>加入案件</translation>
    </message>
    <message>
        <source>CrashSpeed — %1[*] — %2</source>
        <translation>CrashSpeed — %1[*] — %2</translation>
    </message>
    <message>
        <source>CrashSpeed — %1[*]</source>
        <translation>CrashSpeed — %1[*]</translation>
    </message>
    <message>
        <source>Calculation %1 of the case: your edits here change it.</source>
        <translation>案件的计算 %1：在此处的编辑将修改该项计算。</translation>
    </message>
    <message>
        <source>Calculation %1 of the case, “%2”: your edits here change it.</source>
        <translation>案件的计算 %1“%2”：在此处的编辑将修改该项计算。</translation>
    </message>
    <message>
        <source>The case is full: a case holds at most %1 calculations.</source>
        <translation>案件已满：一个案件最多可有 %1 项计算。</translation>
    </message>
    <message>
        <source>Added as calculation %1 of the case.</source>
        <translation>已作为案件的计算 %1 加入。</translation>
    </message>
    <message>
        <source>Calculation %1</source>
        <translation>计算 %1</translation>
    </message>
    <message>
        <source>e.g. Car A, braking</source>
        <translation>例如：甲车，制动</translation>
    </message>
    <message>
        <source>&amp;Label:</source>
        <translation>标签(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Notes (printed in the report):</source>
        <translation>说明（打印在报告中）(&amp;N)：</translation>
    </message>
    <message>
        <source>Calculation %1 removed (Edit ▸ Undo brings it back).</source>
        <translation>已删除计算 %1（“编辑 ▸ 撤销”可恢复）。</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <source>The image could not be written; any file already there is unchanged.

%1</source>
        <translation>无法写入图像；原有文件未被改动。

%1</translation>
    </message>
    <message>
        <source>Write the speed identification report of the case as PDF, or as OpenDocument text for a word processor</source>
        <translation>将本案的车速鉴定报告写成 PDF，或写成可在文字处理软件中编辑的 OpenDocument 文本</translation>
    </message>
    <message>
        <source>&amp;Export Report…</source>
        <translation>导出车速鉴定报告(&amp;E)…</translation>
    </message>
    <message>
        <source>Copy Re&amp;sults</source>
        <translation>复制结果(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Go to Navigator</source>
        <translation>转到导航栏(&amp;G)</translation>
    </message>
    <message>
        <source>&amp;Previous Form</source>
        <translation>上一项(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <source>The user guide, at the page of the current form</source>
        <translation>打开用户指南中当前形态的页面</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>Every command that has a key</source>
        <translation>所有设有快捷键的命令</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>上一项</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>下一项</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>恢复默认</translation>
    </message>
    <message>
        <source>Copy Results</source>
        <translation>复制结果</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>放大</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>缩小</translation>
    </message>
    <message>
        <source>Remove Calculation</source>
        <translation>删除计算</translation>
    </message>
    <message>
        <source>Other calculations take inputs from calculation %1:</source>
        <translation>其他计算引用了计算 %1 的结果：</translation>
    </message>
    <message>
        <source>Remove it? Those inputs then keep their current values (or bands) as typed values.</source>
        <translation>是否删除？这些输入将以当前数值（或范围）保留为输入值。</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>删除(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Keep</source>
        <translation>保留(&amp;K)</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::MessageView</name>
    <message>
        <source>Part of the ranges has no physical solution (%1 of %2 sampled points); the band covers the rest.</source>
        <translation>部分输入范围无物理解（%2 个采样点中有 %1 个）；取值区间只涵盖有解的部分。</translation>
    </message>
    <message>
        <source>Values are at the midpoint of each range; the band is the smallest and largest value over all the ranges.</source>
        <translation>结果按各范围的中点计算；取值区间为所有范围内的最小值与最大值。</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Basis of the coefficients</source>
        <translation>系数取值依据</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>注</translation>
    </message>
    <message>
        <source>Errata of the reference applied here</source>
        <translation>本形态采用的参考文献勘误</translation>
    </message>
    <message>
        <source>Values are at the midpoint of each range, this calculation&apos;s and those of the calculations it takes inputs from; the band is the smallest and largest value over all of them.</source>
        <translation>结果按各范围的中点计算，包括本计算及其取值来源计算的范围；取值区间为所有这些范围内的最小值与最大值。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::Navigator</name>
    <message>
        <source>Pedestrian throw (Batista 2008)</source>
        <translation>行人抛距（Batista 2008）</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 Annex B</source>
        <translation>GB/T 33195-2016 附录 B</translation>
    </message>
    <message>
        <source>Forms and tables</source>
        <translation>事故形态与参考表</translation>
    </message>
    <message>
        <source>GB/T 33195-2016 (Table A.1, 5.2)</source>
        <translation>GB/T 33195-2016（表 A.1、5.2）</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ResultView</name>
    <message>
        <source>RESULTS</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>band (min – max)</source>
        <translation>取值区间（最小 – 最大）</translation>
    </message>
    <message>
        <source>Reference: %1</source>
        <translation>依据：%1</translation>
    </message>
    <message>
        <source>Output id: %1</source>
        <translation>结果标识：%1</translation>
    </message>
    <message>
        <source>The bar spans the band of %1 over the ranged inputs; the line marks the nominal value.</source>
        <translation>色条表示 %1 在各输入范围内的取值区间；竖线为名义值。</translation>
    </message>
    <message>
        <source>Band of %1</source>
        <translation>%1 的取值区间</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::ResultsText</name>
    <message>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>invalid: %1</source>
        <translation>无效：%1</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Basis of the coefficients</source>
        <translation>系数取值依据</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SolutionsView</name>
    <message>
        <source>Solutions</source>
        <translation>解</translation>
    </message>
    <message>
        <source>used by the results</source>
        <translation>结果采用的解</translation>
    </message>
    <message>
        <source>other root</source>
        <translation>另一个根</translation>
    </message>
    <message>
        <source>No physical solution for these inputs: no root gives back the measured distances.</source>
        <translation>这些输入无物理解：没有根能复现所测距离。</translation>
    </message>
    <message>
        <source>None of the roots is a physical solution.</source>
        <translation>没有一个根是物理解。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SweepCanvas</name>
    <message>
        <source>Result against an input</source>
        <translation>结果随输入变化</translation>
    </message>
    <message>
        <source>current case</source>
        <translation>当前工况</translation>
    </message>
    <message>
        <source>band of %1</source>
        <translation>%1 的取值区间</translation>
    </message>
    <message>
        <source>range of %1</source>
        <translation>%1 的输入范围</translation>
    </message>
    <message>
        <source>%1 against %2</source>
        <translation>%1 随 %2 的变化</translation>
    </message>
    <message>
        <source>Results are not current</source>
        <translation>结果不是当前结果</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::SweepChart</name>
    <message>
        <source>&amp;Against:</source>
        <translation>横轴(&amp;A)：</translation>
    </message>
    <message>
        <source>&amp;Plot:</source>
        <translation>纵轴(&amp;P)：</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <translation>%1（默认）</translation>
    </message>
    <message>
        <source>The input swept along the horizontal axis; the other inputs keep their values.</source>
        <translation>沿横轴变化的输入量；其余输入保持当前值。</translation>
    </message>
    <message>
        <source>The result drawn on the vertical axis.</source>
        <translation>纵轴所绘的结果。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TeachingEntries</name>
    <message>
        <source>Teaching and verification</source>
        <translation>教学与验证</translation>
    </message>
    <message>
        <source>Paper verification (Batista 2008 Tables 1, 2, 6–8)</source>
        <translation>文献验证（Batista 2008 表 1、2、6–8）</translation>
    </message>
    <message>
        <source>Errata of the references</source>
        <translation>参考文献勘误</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TornadoChart</name>
    <message>
        <source>Tornado: no uncertain input</source>
        <translation>龙卷风图：无不确定输入</translation>
    </message>
    <message>
        <source>Effect of each uncertain input on %1</source>
        <translation>各不确定输入对 %1 的影响</translation>
    </message>
    <message>
        <source>input at its %1 … %2 percentile</source>
        <translation>输入取%1 … %2 百分位数</translation>
    </message>
    <message>
        <source>nominal %1</source>
        <translation>名义值 %1</translation>
    </message>
    <message>
        <source>nominal</source>
        <translation>名义值</translation>
    </message>
    <message>
        <source>input at its %1 percentile</source>
        <translation>输入取%1 百分位数</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::TrajectoryChart</name>
    <message>
        <source>Pedestrian throw on the graded road (to scale), Batista (2008) Fig. 1</source>
        <translation>行人在坡道上的抛射（按比例），参见 Batista (2008) 图 1</translation>
    </message>
    <message>
        <source>horizontal distance from first contact (m)</source>
        <translation>距首次接触点的水平距离（m）</translation>
    </message>
    <message>
        <source>height (m)</source>
        <translation>高度（m）</translation>
    </message>
    <message>
        <source>road</source>
        <translation>路面</translation>
    </message>
    <message>
        <source>launch, first ground impact, rest</source>
        <translation>抛出点、第一落地点、停止位置</translation>
    </message>
    <message>
        <source>contact</source>
        <translation>接触</translation>
    </message>
    <message>
        <source>flight</source>
        <translation>飞行</translation>
    </message>
    <message>
        <source>slide</source>
        <translation>滑移</translation>
    </message>
    <message>
        <source>contact %1 = %2 m</source>
        <extracomment>%1 is the symbol s0 (with its subscript), %2 the distance.</extracomment>
        <translation>接触距离 %1 = %2 m</translation>
    </message>
    <message>
        <source>flight %1 = %2 m</source>
        <extracomment>%1 is the symbol s1 (with its subscript), %2 the distance.</extracomment>
        <translation>飞行距离 %1 = %2 m</translation>
    </message>
    <message>
        <source>slide %1 = %2 m</source>
        <extracomment>%1 is the symbol s2 (with its subscript), %2 the distance.</extracomment>
        <translation>滑移距离 %1 = %2 m</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyInputs</name>
    <message>
        <source>value</source>
        <translation>取值</translation>
    </message>
    <message>
        <source>low</source>
        <translation>下限</translation>
    </message>
    <message>
        <source>high</source>
        <translation>上限</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>sd</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>min</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>mode</source>
        <translation>众数</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>Fixed at the panel&apos;s value</source>
        <translation>固定为面板中的取值</translation>
    </message>
    <message>
        <source>%1, as typed</source>
        <translation>%1，按输入值</translation>
    </message>
    <message>
        <source>%1, from the panel&apos;s value; type to set it</source>
        <translation>%1，取自面板中的取值；输入数值可另行设定</translation>
    </message>
    <message>
        <source>Not a number: %1</source>
        <translation>不是数值：%1</translation>
    </message>
    <message>
        <source>Correlation coefficient, strictly between −1 and 1; both inputs must be normal</source>
        <translation>相关系数，须严格介于 −1 与 1 之间；两个输入均须为正态分布</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>fixed (panel&apos;s value)</source>
        <translation>固定（面板取值）</translation>
    </message>
    <message>
        <source>uniform</source>
        <translation>均匀分布</translation>
    </message>
    <message>
        <source>normal, truncated</source>
        <translation>截断正态分布</translation>
    </message>
    <message>
        <source>triangular</source>
        <translation>三角分布</translation>
    </message>
    <message>
        <source>Distribution of %1 in the Monte Carlo run</source>
        <translation>蒙特卡罗模拟中 %1 的分布</translation>
    </message>
    <message>
        <source>Back to the panel&apos;s value or range</source>
        <translation>恢复为面板中的取值或范围</translation>
    </message>
    <message>
        <source>Correlations between normal inputs:</source>
        <translation>正态分布输入之间的相关系数：</translation>
    </message>
    <message>
        <source>Add correlation</source>
        <translation>添加相关系数</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <extracomment>The accessible name of a distribution parameter field: &quot;mean of v_C0&quot;.</extracomment>
        <translation>%2 的%1</translation>
    </message>
    <message>
        <source>Correlation coefficient r</source>
        <translation>相关系数 r</translation>
    </message>
    <message>
        <source>Remove this correlation</source>
        <translation>删除此相关关系</translation>
    </message>
    <message>
        <source>First input of the correlation</source>
        <translation>相关关系的第一个输入</translation>
    </message>
    <message>
        <source>Second input of the correlation</source>
        <translation>相关关系的第二个输入</translation>
    </message>
    <message>
        <source>Back to the panel&apos;s value or range of %1</source>
        <translation>%1 恢复为面板中的数值或范围</translation>
    </message>
    <message>
        <source>Follows calculation %1 sample by sample</source>
        <translation>逐样本随计算 %1 变化</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyModel</name>
    <message>
        <source>The uncertainty set-up belongs to another form.</source>
        <translation>该不确定度设置属于另一计算形态。</translation>
    </message>
    <message>
        <source>Correct %1 first: %2</source>
        <translation>请先更正 %1：%2</translation>
    </message>
    <message>
        <source>Percentiles: “%1” is not a number; separate the percentiles with spaces or semicolons (a comma is a decimal sign).</source>
        <translation>百分位数：“%1”不是数；各百分位数之间请以空格或分号分隔（逗号视为小数点）。</translation>
    </message>
    <message>
        <source>Percentiles: %1.</source>
        <translation>百分位数：%1。</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::UncertaintyView</name>
    <message>
        <source>The values or the set-up changed since this run: run again to update it.</source>
        <translation>自本次运行以来取值或设置已更改：请重新运行以更新结果。</translation>
    </message>
    <message>
        <source>Running %1 samples…</source>
        <translation>正在运行 %1 个样本…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <source>The run did not start: %1</source>
        <translation>未能开始运行：%1</translation>
    </message>
    <message>
        <source>Cancelled: run again for results.</source>
        <translation>已取消：请重新运行以获得结果。</translation>
    </message>
    <message>
        <source>%1 samples, seed %2; %3 without a physical solution.</source>
        <translation>样本数 %1，随机种子 %2；其中 %3 个无物理解。</translation>
    </message>
    <message>
        <source>%1: no sample gave a value.</source>
        <translation>%1：没有样本得出数值。</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>standard deviation</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>%1 percentile</source>
        <translation>%1 百分位数</translation>
    </message>
    <message>
        <source>minimum</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>samples used / without a value</source>
        <translation>有效样本数 / 无值样本数</translation>
    </message>
    <message>
        <source>Samples N:</source>
        <translation>样本数 N：</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <source>Number of Monte Carlo samples (up to %1 here)</source>
        <translation>蒙特卡罗样本数（此处最多 %1）</translation>
    </message>
    <message>
        <source>The same N, seed and set-up give the same digits on every computer</source>
        <translation>相同的 N、随机种子和设置在任何计算机上都得出相同的数字</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Output:</source>
        <translation>结果：</translation>
    </message>
    <message>
        <source>Histogram</source>
        <translation>直方图</translation>
    </message>
    <message>
        <source>Cumulative</source>
        <translation>累积分布</translation>
    </message>
    <message>
        <source>Tornado</source>
        <translation>龙卷风图（敏感性）</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>统计量</translation>
    </message>
    <message>
        <source>Statistic</source>
        <translation>统计量</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>&amp;Keep in the case and report</source>
        <translation>保存到案件和报告(&amp;K)</translation>
    </message>
    <message>
        <source>Save this set-up (distributions, N, seed, correlations) with the panel&apos;s calculation in the case file, and print it with its statistics and charts in the report</source>
        <translation>将此设置（分布、样本数、种子、相关系数）随本面板的计算保存到案件文件，并连同统计结果和图表打印在报告中</translation>
    </message>
    <message>
        <source>%1 Not taken: the set-up reports %2.</source>
        <translation>%1 未采用：当前设置报告的百分位数为 %2。</translation>
    </message>
    <message>
        <source>The percentiles reported for every output, in percent, separated by spaces or semicolons (1 to %1, each 0 to 100)</source>
        <translation>每个输出量报告的百分位数（单位 %），以空格或分号分隔（1 至 %1 个，每个 0 至 100）</translation>
    </message>
    <message>
        <source>&amp;Percentiles (%):</source>
        <translation>百分位数(&amp;P) (%)：</translation>
    </message>
    <message>
        <source>%1: mean %2, sd %3</source>
        <translation>%1：均值 %2，标准差 %3</translation>
    </message>
    <message>
        <source>; median %1</source>
        <translation>；中位数 %1</translation>
    </message>
    <message>
        <source>; %1 % interval %2 … %3</source>
        <translation>；%1 % 区间 %2 … %3</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::VerificationChart</name>
    <message>
        <source>Computed against measured or simulated impact speed, Batista (2008) Tables 1, 2, 6, 7, 8</source>
        <translation>计算值与实测或仿真碰撞速度对比，Batista (2008) 表 1、2、6、7、8</translation>
    </message>
    <message>
        <source>measured or simulated impact speed (km/h)</source>
        <translation>实测或仿真碰撞速度 (km/h)</translation>
    </message>
    <message>
        <source>computed = reference</source>
        <translation>计算值 = 参考值</translation>
    </message>
    <message>
        <source>±15 %</source>
        <translation>±15 %</translation>
    </message>
    <message>
        <source>computed %1 (km/h)</source>
        <extracomment>%1 is the symbol v_C0 with its subscript.</extracomment>
        <translation>%1 计算值 (km/h)</translation>
    </message>
</context>
<context>
    <name>crashspeed::ui::VerificationView</name>
    <message>
        <source>Paper verification: Batista (2008) Tables 1, 2, 6, 7, 8</source>
        <translation>文献验证：Batista (2008) 表 1、2、6、7、8</translation>
    </message>
    <message>
        <source>Each row is computed now from its inputs by the same form the panels use, with the corrected captions of the errata. Δ = |computed − printed|; up to %1 it is the printed rounding (green), beyond it the print differs (orange, see the note). Err is the paper&apos;s (reference − mean)/reference. The chart shows the mean of each row&apos;s computed bounds, with a bar from the lower to the upper bound.</source>
        <translation>每一行均由其输入、以各面板所用的同一计算形态即时计算，并采用按勘误修正的表标题参数。Δ = |计算值 − 原文值|；Δ 不超过 %1 时为原文的舍入误差（绿色），超过时为原文数值有出入（橙色，见备注）。Err 为该文献的 (参考值 − 均值)/参考值。图中显示每行计算所得上下限的均值，并以误差棒标出从下限到上限的范围。</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Form: %2. Inputs: %3 (errata %4).</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;计算形态：%2。输入：%3（勘误 %4）。</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>行</translation>
    </message>
    <message>
        <source>v_C0 %1 (km/h)</source>
        <translation>v_C0 %1 (km/h)</translation>
    </message>
    <message>
        <source>%1 printed</source>
        <translation>%1 原文值</translation>
    </message>
    <message>
        <source>%1 computed</source>
        <translation>%1 计算值</translation>
    </message>
    <message>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <source>mean (km/h)</source>
        <translation>均值 (km/h)</translation>
    </message>
    <message>
        <source>Err (%)</source>
        <translation>Err (%)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
</context>
<context>
    <name>report</name>
    <message>
        <source>the report&apos;s layout has no page</source>
        <translation>报告的版面没有页面</translation>
    </message>
    <message>
        <source>the report would have %1 pages, more than the %2 a report may have</source>
        <translation>报告将有 %1 页，超过报告允许的 %2 页</translation>
    </message>
    <message>
        <source>the report&apos;s layout is %1 pixels long, which %2 pages cannot hold</source>
        <translation>报告的版面长 %1 像素，%2 页容纳不下</translation>
    </message>
    <message>
        <source>block %1 of the report is laid out outside its %2 pages</source>
        <translation>报告的第 %1 块排版在其 %2 页之外</translation>
    </message>
    <message>
        <source>block %1 of the report is not laid out</source>
        <translation>报告的第 %1 块未排版</translation>
    </message>
    <message>
        <source>block %1 of the report is laid out above the one before it</source>
        <translation>报告的第 %1 块排在其前一块之上</translation>
    </message>
    <message>
        <source>the report&apos;s layout is empty</source>
        <translation>报告的版面为空</translation>
    </message>
    <message>
        <source>the end of the report is laid out on page %1, not on the last (%2)</source>
        <translation>报告的结尾排在第 %1 页，而不是最后一页（%2）</translation>
    </message>
    <message>
        <source>the report was cancelled</source>
        <translation>报告已取消</translation>
    </message>
    <message>
        <source>the report needs a QGuiApplication (fonts)</source>
        <translation>报告需要 QGuiApplication（字体）</translation>
    </message>
    <message>
        <source>cannot paint on the output device</source>
        <translation>无法在输出设备上绘制</translation>
    </message>
    <message>
        <source>cannot start page %1 of %2 on the output device</source>
        <translation>无法在输出设备上开始第 %1 页（共 %2 页）</translation>
    </message>
    <message>
        <source>cannot finish painting the report on the output device</source>
        <translation>无法在输出设备上完成报告的绘制</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>cannot write %1: the OpenDocument writer failed</source>
        <translation>无法写入 %1：OpenDocument 写入失败</translation>
    </message>
</context>
</TS>
