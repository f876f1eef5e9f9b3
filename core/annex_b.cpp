// GB/T 33195-2016 Annex B, Tables B.1-B.5, every value as printed. English
// labels follow GLOSSARY.md; Chinese labels are the standard's.
#include "annex_b.h"

#include "find_by.h"

namespace crashspeed {
namespace {

// A printed range "a~b".
std::optional<AnnexValue> range(double lo, double hi) { return AnnexValue{lo, hi, false}; }
// A printed single value "a".
std::optional<AnnexValue> value(double v) { return AnnexValue{v, v, false}; }
// A printed "约a" (about a).
std::optional<AnnexValue> about(double v) { return AnnexValue{v, v, true}; }
// A printed "约a~b".
std::optional<AnnexValue> aboutRange(double lo, double hi) { return AnnexValue{lo, hi, true}; }

// B.1 row: four ranges, columns dry <48, dry >48, wet <48, wet >48 km/h (erratum G8).
AnnexRow b1Row(const char* group, const char* groupZh, const char* label, const char* labelZh,
               double a, double b, double c, double d, double e, double f, double g, double h) {
    return {group, groupZh, label, labelZh, {range(a, b), range(c, d), range(e, f), range(g, h)}};
}

AnnexTable tableB1() {
    AnnexTable t;
    t.id = "B.1";
    t.title = "Reference sliding adhesion coefficients of cars";
    t.titleZh = "汽车滑动附着系数参考值";
    t.quantity = "φ";
    t.columns = {{"dry, below 48 km/h", "干燥，48 km/h 以下"},
                 {"dry, above 48 km/h", "干燥，48 km/h 以上"},
                 {"wet, below 48 km/h", "潮湿，48 km/h 以下"},
                 {"wet, above 48 km/h", "潮湿，48 km/h 以上"}};
    t.rows = {
        b1Row("concrete", "混凝土路面", "new", "新铺装", 0.80, 1.00, 0.70, 0.85, 0.50, 0.80, 0.40, 0.75),
        b1Row("concrete", "混凝土路面", "lightly worn", "路面磨耗较小", 0.60, 0.80, 0.60, 0.75, 0.45, 0.70, 0.45, 0.65),
        b1Row("concrete", "混凝土路面", "heavily worn", "路面磨耗较大", 0.55, 0.75, 0.50, 0.65, 0.45, 0.65, 0.45, 0.60),
        b1Row("asphalt", "沥青路面", "new", "新铺装", 0.80, 1.00, 0.60, 0.70, 0.50, 0.80, 0.45, 0.75),
        b1Row("asphalt", "沥青路面", "lightly worn", "路面磨耗较小", 0.60, 0.80, 0.55, 0.70, 0.45, 0.70, 0.40, 0.65),
        b1Row("asphalt", "沥青路面", "heavily worn", "路面磨耗较大", 0.55, 0.75, 0.45, 0.65, 0.45, 0.65, 0.40, 0.60),
        b1Row("asphalt", "沥青路面", "excess tar", "焦油过多", 0.50, 0.60, 0.35, 0.60, 0.30, 0.60, 0.25, 0.55),
        b1Row("", "", "gravel", "砂石路面", 0.40, 0.70, 0.40, 0.70, 0.45, 0.75, 0.45, 0.75),
        b1Row("", "", "cinders", "灰渣路面", 0.50, 0.70, 0.50, 0.70, 0.65, 0.75, 0.65, 0.75),
        b1Row("", "", "ice", "冰路面", 0.10, 0.25, 0.07, 0.20, 0.05, 0.10, 0.05, 0.10),
        b1Row("", "", "snow", "雪路面", 0.30, 0.55, 0.35, 0.55, 0.30, 0.60, 0.30, 0.60),
    };
    t.notes = {"The printed header is garbled (erratum G8); the columns are the road surface dry or wet, "
               "each for an initial speed below and above 48 km/h, as the structure of the values shows."};
    t.notesZh = {"原表表头排版错乱（勘误 G8）；各列为路面干燥、潮湿，各分初速度 48 km/h 以下与 48 km/h 以上。"};
    return t;
}

AnnexTable tableB2() {
    AnnexTable t;
    t.id = "B.2";
    t.title = "Body sliding friction coefficients after rollover";
    t.titleZh = "翻车时车身滑动摩擦系数参考值";
    t.quantity = "μ";
    t.columns = {{"friction coefficient", "摩擦系数"}};
    t.rows = {
        {"", "", "side of a truck body sliding on concrete", "卡车的侧面车身在混凝土路面上滑行", {range(0.3, 0.4)}},
        {"", "", "overturned car sliding on concrete", "翻车的轿车在混凝土路面上滑行", {value(0.3)}},
        {"", "", "overturned car sliding on coarse asphalt", "翻车的轿车在粗沥青路面上滑行", {value(0.4)}},
        {"", "", "overturned car sliding on a gravel road", "翻车的轿车在石子路面上滑行", {range(0.5, 0.7)}},
        {"", "", "overturned car sliding on dry grass", "翻车的轿车在干燥的草丛上滑行", {value(0.5)}},
        {"", "", "body panel on asphalt", "车身外板对沥青路面", {value(0.4)}},
        {"", "", "body panel on a dirt road", "车身外板对泥土路面", {value(0.2)}},
        {"", "", "body panel on body panel", "车身外板对车身外板", {value(0.6)}},
        {"", "", "overturned motorcycle sliding", "翻倒摩托车的滑行", {range(0.55, 0.7)}},
    };
    return t;
}

AnnexTable tableB3() {
    AnnexTable t;
    t.id = "B.3";
    t.title = "Motorcycle sliding adhesion coefficients";
    t.titleZh = "摩托车滑动附着系数参考值";
    t.quantity = "φ";
    t.columns = {{"rear brake only", "只后轮制动"}, {"both brakes", "前后轮都制动"}};
    t.rows = {
        {"", "", "Honda SL125", "本田 SL125", {range(0.31, 0.40), range(0.53, 0.67)}},
        {"", "", "Toyota 3.50", "丰田 3.50", {range(0.36, 0.43), range(0.62, 0.72)}},
        {"", "", "Toyota XAS00R", "丰田 XAS00R", {range(0.35, 0.42), range(0.65, 0.76)}},
        {"", "", "BMW R900", "BMW R900", {range(0.31, 0.42), range(0.72, 0.87)}},
        {"", "", "Harley-Davidson FLH", "Harley DavidsonFLH", {range(0.36, 0.51), range(0.63, 0.88)}},
    };
    t.notes = {"“丰田” (Toyota) is shown as printed in the standard; Toyota makes no motorcycles, so the "
               "source probably means another maker (erratum G9)."};
    t.notesZh = {"“丰田”按标准原文照录；丰田公司不生产摩托车，原始资料可能指其他厂商（勘误 G9）。"};
    return t;
}

AnnexTable tableB4() {
    AnnexTable t;
    t.id = "B.4";
    t.title = "Friction coefficients between a clothed body and the ground";
    t.titleZh = "着装人体与地面摩擦系数参考值";
    t.quantity = "μ";
    t.columns = {{"male (71 kg)", "男（体重71Kg）"}, {"female (44 kg)", "女（体重44Kg）"}};
    t.rows = {
        {"", "", "asphalt", "沥青路面", {about(0.52), about(0.44)}},
        {"", "", "concrete", "混凝土路面", {about(0.42), about(0.44)}},
        {"", "", "cement road", "水泥路面", {about(0.32), about(0.26)}},
        {"", "", "stone-paved road", "铺石路", {about(0.57), about(0.5)}},
        {"", "", "clay", "粘土路面", {about(0.52), about(0.48)}},
        {"", "", "dry beach sand", "海岸干燥沙地", {about(0.44), about(0.5)}},
        {"", "", "wet beach sand", "海岸湿润沙地", {about(0.52), about(0.56)}},
        {"", "", "crushed stone", "碎石路面", {about(0.46), about(0.5)}},
        {"", "", "mown lawn", "修整过的草坪", {about(0.35), about(0.36)}},
        {"", "", "unmown lawn", "未修整过的草坪", {about(0.46), about(0.52)}},
        {"", "", "tall grass", "较高的草丛", {about(0.54), about(0.56)}},
        {"", "", "short grass", "较低的草丛", {about(0.56), about(0.65)}},
        {"", "", "dry field", "旱田", {about(0.58), about(0.59)}},
    };
    return t;
}

AnnexTable tableB5() {
    AnnexTable t;
    t.id = "B.5";
    t.title = "Rolling resistance coefficients of cars";
    t.titleZh = "汽车滚动阻力系数参考值";
    t.quantity = "f";
    t.columns = {{"rolling resistance coefficient f", "滚动阻力系数f"}};
    t.rows = {
        {"", "", "good smooth asphalt", "良好的平滑沥青铺装路", {about(0.01)}},
        {"", "", "good smooth concrete", "良好的平滑混凝土铺装路", {about(0.011)}},
        {"", "", "good rough concrete", "良好的粗石混凝土铺装路", {about(0.014)}},
        {"", "", "good stone-block pavement", "良好的石块铺装路", {about(0.02)}},
        {"", "", "well-kept level unpaved road", "修正好的平坦无铺装路", {about(0.04)}},
        {"", "", "poorly kept stone-block pavement", "修正不良的石块铺装路", {about(0.08)}},
        {"", "", "fresh sand road", "新的砂路", {about(0.12)}},
        {"", "", "sand or stony road", "砂或石质路", {about(0.16)}},
        {"", "", "loose gravel or clay road", "松散的砂石或粘土道路", {aboutRange(0.2, 0.3)}},
    };
    return t;
}

} // namespace

const std::vector<AnnexTable>& annexTables() {
    static const std::vector<AnnexTable> all = {tableB1(), tableB2(), tableB3(), tableB4(), tableB5()};
    return all;
}

const AnnexTable* findAnnexTable(std::string_view id) { return findBy(annexTables(), &AnnexTable::id, id); }

} // namespace crashspeed
