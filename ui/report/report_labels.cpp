#include "report/report_labels.h"

#include "find_by.h"

namespace crashspeed::report {
namespace {

struct Label {
    const char* key;
    const char* en;
    const char* zh;
};

// clang-format off
const Label kLabels[] = {
    {"title", "Forensic expert opinion", "司法鉴定意见书"},
    {"subtitle", "Vehicle speed identification report (GB/T 33195-2016)", "车速鉴定报告（GB/T 33195-2016《道路交通事故车辆速度鉴定》）"},
    {"caseNumber", "Case number", "案件编号"},
    {"commissioningParty", "Commissioning party", "委托方"},
    {"accepted", "Date of acceptance", "受理时间"},
    {"institution", "Identification institution", "鉴定机构"},
    {"examiners", "Examiners", "鉴定人"},
    {"certificate", "certificate", "执业证号"},
    {"materials", "Examination materials", "检材"},
    {"summary", "Case summary", "简要案情"},
    {"vehicleData", "Vehicle technical data", "车辆相关技术参数"},
    {"damage", "Damage", "损坏状况"},
    {"notes", "Notes", "备注"},
    {"none", "—", "—"},
    {"section.opinion", "5 Opinion", "五、鉴定意见"},
    {"section.signature", "6 Signatures", "六、落款"},
    {"section.attachments", "7 Attachments", "七、附件"},
    {"section.integrity", "Verification data", "数据校验"},
    {"calculation", "Calculation %1: %2", "计算 %1：%2"},
    {"principle", "Calculation principle and formulas", "计算原理及公式"},
    {"inputs", "Inputs", "使用参数"},
    {"symbol", "Symbol", "符号"},
    {"quantity", "Quantity", "参数名称"},
    {"value", "Value", "取值"},
    {"unit", "Unit", "单位"},
    {"basis", "Basis", "取值依据"},
    {"notUsed", "(not used by this form)", "（本形态未使用）"},
    {"rangeNote", "A value given with two ends is a range: the result is computed at its midpoint, and the range of every result covers all combinations of the ranged inputs.", "给出上下限的取值为取值范围：结果按其中值计算，结果范围涵盖各取值范围的全部组合。"},
    {"results", "Results", "计算结果"},
    {"result", "Result", "结果"},
    {"range", "Range", "范围"},
    {"noResult", "No result: %1", "无计算结果：%1"},
    {"warnings", "Warnings", "提示"},
    {"errata", "Errata of the reference applied", "所依据文献的勘误"},
    {"calcNotes", "Examiner's notes", "鉴定人说明"},
    {"chart", "Figure %1: %2 against %3, the other inputs as above; the dot marks this calculation.", "图 %1：%2 随 %3 的变化（其余参数同上），圆点为本次计算。"},
    {"mc.title", "Uncertainty (Monte Carlo)", "不确定度分析（蒙特卡洛法）"},
    {"mc.intro", "%1 samples drawn with seed %2. Each uncertain input below follows its distribution; every other input is fixed at its value above. Percentiles interpolate linearly between order statistics (Hyndman–Fan type 7). The same N, seed and inputs give the same digits on any computer.", "以随机种子 %2 抽取 %1 个样本。下列各不确定参数按其分布取值，其余参数取上表所列数值。百分位数按顺序统计量线性插值（Hyndman–Fan 第 7 类）。样本数、种子和参数相同，则在任何计算机上结果完全相同。"},
    {"mc.distribution", "Distribution", "分布"},
    {"mc.parameters", "Parameters", "分布参数"},
    {"mc.uniform", "uniform", "均匀分布"},
    {"mc.normal", "normal, truncated to the valid range", "正态分布（截断于有效范围）"},
    {"mc.triangular", "triangular", "三角分布"},
    {"mc.uniformParams", "low %1, high %2", "下限 %1，上限 %2"},
    {"mc.normalParams", "mean %1, standard deviation %2", "均值 %1，标准差 %2"},
    {"mc.triangularParams", "min %1, mode %2, max %3", "最小 %1，众数 %2，最大 %3"},
    {"mc.noInputs", "No input is uncertain: every sample is the calculation above.", "无不确定参数：每个样本均与上述计算相同。"},
    {"mc.correlations", "Correlations", "相关系数"},
    {"mc.statistics", "Monte Carlo statistics", "蒙特卡洛统计结果"},
    {"mc.chainIntro", "%1 samples drawn with seed %2, each drawn once for the whole chain of %3: a sample draws every uncertain input below, of whichever calculation it belongs to, from its distribution and pushes them through the chain in order, so that an input taken from another calculation takes that calculation's result for the same sample. Every other input is fixed at its value in its calculation. The statistics of the other calculations' outputs are those of these samples (a calculation's own run, if it has one, draws other samples and may differ in the last digits). Percentiles interpolate linearly between order statistics (Hyndman–Fan type 7). The same N, seed and inputs give the same digits on any computer.", "以随机种子 %2 抽取 %1 个样本，每个样本对由%3 组成的整个计算链只抽取一次：下列各项计算的不确定参数按其分布取值，按计算链的顺序依次代入计算，取自其他计算的参数取同一样本中该项计算的结果。其余参数取其所在计算所列数值。计算链中其他计算的输出统计结果取自本次样本（该项计算自身的蒙特卡洛分析另行抽样，末位数字可能略有不同）。百分位数按顺序统计量线性插值（Hyndman–Fan 第 7 类）。样本数、种子和参数相同，则在任何计算机上结果完全相同。"},
    {"mc.chainStatistics", "Monte Carlo statistics of every output of the chain", "计算链各项输出的蒙特卡洛统计结果"},
    {"mc.calculation", "Calculation", "计算"},
    {"mc.mean", "Mean", "均值"},
    {"mc.sd", "SD", "标准差"},
    {"mc.percentile", "P%1", "P%1"},
    {"mc.failed", "%1 of %2 samples have no physical solution and are left out of the statistics.", "%2 个样本中有 %1 个无物理解，未计入统计。"},
    {"mc.allOk", "Every sample has a physical solution.", "全部样本均有物理解。"},
    {"mc.error", "The Monte Carlo set-up cannot be run: %1", "蒙特卡洛设置无法运行：%1"},
    {"mc.noValue", "no sample gave a value", "无样本得出数值"},
    {"mc.chart", "Figure %1: distribution of %2 over the samples (bars: histogram; line: cumulative distribution; dashed: the %3 percentiles).", "图 %1：样本中 %2 的分布（柱：直方图；曲线：累积分布；虚线：%3 百分位数）。"},
    {"mc.frequency", "share of samples", "样本占比"},
    {"mc.cumulative", "cumulative", "累积"},
    {"technicalBasis1", "GB/T 33195-2016 Identification of the speed of vehicles involved in road traffic accidents", "GB/T 33195-2016《道路交通事故车辆速度鉴定》"},
    {"technicalBasis2", "Batista, M. (2008): A simple throw model for frontal vehicle–pedestrian collisions", "Batista, M. (2008)：车辆与行人正面碰撞的简易抛射模型"},
    {"opinionEmpty", "(to be completed by the examiners)", "（由鉴定人填写）"},
    {"examinerSignature", "Examiner (signature)", "鉴定人（签字）"},
    {"institutionSeal", "Identification institution (seal)", "鉴定机构（盖章）"},
    {"date", "Date", "日期"},
    {"attachment", "Attachment %1", "附件 %1"},
    {"role.scene-diagram", "Accident scene diagram", "道路交通事故现场图"},
    {"role.supplementary", "Supplementary survey data", "补充勘验信息数据"},
    {"role.other", "Other material", "其他材料"},
    {"noAttachments", "No attachments are recorded in the case.", "案件未附材料。"},
    {"imageUnreadable", "(the image could not be decoded)", "（图像无法解码）"},
    {"bytes", "%1 bytes, SHA-256 %2", "%1 字节，SHA-256 %2"},
    {"text.partial", "This text has %1 lines (%2 characters); only the first %3 lines are printed.", "本文本共 %1 行（%2 个字符），仅打印前 %3 行。"},
    {"text.whole", "This text has %1 lines (%2 characters); every line is printed, but not every line in full.", "本文本共 %1 行（%2 个字符），各行均已打印，但并非每行都完整打印。"},
    {"text.cutLines", "Lines longer than %2 characters (%1 of those printed) are cut there, as marked.", "超过 %2 个字符的行（所打印的行中共 %1 行）已在该处截断并标出。"},
    {"text.fullInCase", "The full text is in the case file; its size and SHA-256 are given below.", "全文保存在案件文件中，其字节数和 SHA-256 校验值见下。"},
    {"text.lineCut", "[… %1 more characters in this line, not printed]", "[… 本行另有 %1 个字符未打印]"},
    {"hashIntro", "SHA-256 of the case's canonical content. Open the case file in CrashSpeed and compare the value it shows: the same value means that the inputs, bases, texts and attachments are those of this report, and the results are recomputed from them.", "案件规范化内容的 SHA-256 校验值。用 CrashSpeed 打开案件文件，比对其显示的校验值：校验值相同，即表明案件的参数、取值依据、文字和附件与本报告一致，计算结果由其重新算得。"},
    {"generated", "Report generated", "报告生成时间"},
    {"page", "Page %1 of %2", "第 %1 页 共 %2 页"},
    {"section.basic", "1 Basic information", "一、基本情况"},
    {"commissionedMatter", "Matter commissioned", "委托事项"},
    {"commissionedMatterText", "Identification of the speeds of the vehicles involved in the road traffic accident", "道路交通事故车辆速度鉴定"},
    {"reportDate", "Date of this report", "鉴定日期"},
    {"section.facts", "2 Case background", "二、基本案情"},
    {"section.materials", "3 Summary of the materials", "三、资料摘要"},
    {"section.attachmentsShort", "Attached materials", "附件材料"},
    {"section.analysis", "4 Analysis", "四、分析说明"},
    {"analysisIntro", "The speeds were computed from the inputs listed for each calculation, each with its basis, by the formulas of the technical basis below; every step of each derivation is shown with the case's values. Speeds are in km/h.", "以下各项计算依据下列技术依据的公式，根据所列参数进行，每一参数均注明取值依据；推论过程逐步列出代入本案数值的各项计算。车速单位为千米/小时（km/h）。"},
    {"part.basis", "Technical basis", "技术依据"},
    {"softwareLine", "Calculations made with CrashSpeed %1 (commit %2)", "计算软件：CrashSpeed %1（提交 %2）"},
    {"principleSentence", "The speed follows from the model of %1 (%2): the quantities below are computed in turn from the inputs, as the derivation shows.", "按 %1（%2）的计算模型，由所列参数依次求出各量，得出车速，见推论过程。"},
    {"derivation", "Derivation", "推论过程"},
    {"calcRef", "calculation %1", "计算 %1"},
    {"calcRefs", "calculations %1", "计算 %1"},
    {"chain.from", "This calculation takes inputs from the results of %1 (see its inputs and the first steps of its derivation).", "本项计算的部分参数取自%1 的计算结果（见使用参数及推论过程的前几步）。"},
    {"chain.principle", "It belongs to the chain of %1. The range of each of its results is the true minimum and maximum of that result over all combinations of the ranged inputs given in the calculations of the whole chain, not an interval passed on from step to step (which would lose the dependence of the steps on the inputs they share).", "本项计算属于由%1 组成的计算链。其各结果的范围，是在整个计算链各项计算中直接给出取值范围的全部参数的所有组合下该结果的真实最小值和最大值，而非逐步传递的区间（逐步传递会丢失各步之间对共用参数的依赖关系）。"},
    {"chain.step", "From calculation %1, %2 = %3, taken as calculation %4's %5 %6", "由计算 %1 得 %2 = %3，作为计算 %4 的%5 %6"},
    {"chain.basis", "taken from output %2 of calculation %1", "取自计算 %1 的输出 %2"},
    {"noDerivation", "The derivation of this calculation cannot be shown; its results are those below.", "本项计算无法列出推论过程，计算结果见下表。"},
    {"opinion.calculation", "From calculation %1 (%2): %3.", "根据计算 %1（%2），%3。"},
    {"opinion.speed", "the %1 was about %2", "%1约为 %2"},
    {"footer", "CrashSpeed %1 (commit %2) · SHA-256 %3…", "CrashSpeed %1（提交 %2）· SHA-256 %3…"},
    {"check.calculation", "Calculation %1", "计算 %1"},
    {"check.calculationLabel", "Calculation %1 (%2)", "计算 %1（%2）"},
    {"endOfReport", "End of report", "报告结束"},
};
// clang-format on

const Label* find(const char* key) { return findBy(kLabels, &Label::key, key); }

} // namespace

bool hasLabel(const char* key) { return find(key) != nullptr; }

QString label(const char* key, casefile::Language lang) {
    const Label* l = find(key);
    if (l == nullptr) {
        return QString::fromUtf8(key);
    }
    return QString::fromUtf8(lang == casefile::Language::Chinese ? l->zh : l->en);
}

} // namespace crashspeed::report
