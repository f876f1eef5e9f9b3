// The view-models without widgets (crashspeed_models alone, no Qt Widgets):
// an edit of a value, a range, a choice, a basis and an uncertainty set-up
// goes one way (the document's command sets it, the model announces it once),
// and undo comes back the same way; the numbers follow Table A.1 row 1.
#include "models/case_document.h"
#include "models/form_model.h"

#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace crashspeed;
using namespace crashspeed::ui;

namespace {

const QString kFrontal = QStringLiteral("gbt-frontal");

int choiceIndex(const InputSpec& spec, const char* id) {
    for (std::size_t c = 0; c < spec.choices.size(); ++c) {
        if (spec.choices[c].id == id) {
            return static_cast<int>(c);
        }
    }
    return -1;
}

double output(const FormModel& model, const char* id) {
    const auto& nominal = model.evaluation().result.nominal;
    return *nominal.output(model.form().outputIndex(id));
}

// Table A.1 row 1, written out (GB/T 33195-2016; Fig. A.2: x1 = (x10 + x11)/2;
// car 2 moving on in its own direction: the minus sign):
// v1 = 105.3·x1 + [m1·√(2φ1 g s1 k1) − m2·√(2φ2 g s2 k2)]/(m1 + m2) × 3.6.
double row1V1(double m1, double m2, double phi1, double phi2, double s1, double s2, double x10, double x11) {
    const double g = 9.8;
    const double x1 = (x10 + x11) / 2;
    return 105.3 * x1 + (m1 * std::sqrt(2 * phi1 * g * s1) - m2 * std::sqrt(2 * phi2 * g * s2)) / (m1 + m2) * 3.6;
}

} // namespace

class TestModels : public QObject {
    Q_OBJECT

private slots:
    void editsGoOneWayAndUndoComesBack();
    void typingInOneFieldIsOneStep();
    void uncertaintySetUpIsACommand();
};

void TestModels::editsGoOneWayAndUndoComesBack() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    QSignalSpy changed(&model, &FormModel::inputChanged);
    QSignalSpy evaluated(&model, &FormModel::evaluated);
    const auto edit = [&](const char* id, auto make, InputEdit kind) {
        const int i = model.indexOf(id);
        const int steps = doc.undoStack()->count();
        doc.editInput(kFrontal, i, make(i), kind);
        QVERIFY2(doc.undoStack()->count() == steps + 1, id);  // one command
        QCOMPARE(changed.size(), 1);  // announced once, by the command
        // The input, or every input (-1) when a choice changed which are used.
        const int announced = changed.takeFirst().at(0).toInt();
        QVERIFY2(announced == i || (kind == InputEdit::choice && announced == -1), id);
        QCOMPARE(evaluated.size(), 1);
        evaluated.clear();
    };
    // The example case's values (resources/examples/gbt-frontal.json), each an edit.
    edit("m1", [&](int i) { return model.withText(i, QStringLiteral("1520")); }, InputEdit::text);
    edit("m2", [&](int i) { return model.withText(i, QStringLiteral("1310")); }, InputEdit::text);
    edit("s1", [&](int i) { return model.withText(i, QStringLiteral("3.2")); }, InputEdit::text);
    edit("s2", [&](int i) { return model.withText(i, QStringLiteral("2.1")); }, InputEdit::text);
    edit("x10", [&](int i) { return model.withText(i, QStringLiteral("0.28")); }, InputEdit::text);
    edit("x11", [&](int i) { return model.withText(i, QStringLiteral("0.46")); }, InputEdit::text);
    // The choices away from their defaults and back (Fig. A.2, car 2 in its own direction).
    const InputSpec& shape = model.spec(model.indexOf("shape"));
    edit("shape", [&](int i) { return model.withChoice(i, choiceIndex(shape, "a1")); }, InputEdit::choice);
    edit("shape", [&](int i) { return model.withChoice(i, choiceIndex(shape, "a2")); }, InputEdit::choice);
    const InputSpec& after = model.spec(model.indexOf("car2_after"));
    edit("car2_after", [&](int i) { return model.withChoice(i, choiceIndex(after, "with-car1")); }, InputEdit::choice);
    edit("car2_after", [&](int i) { return model.withChoice(i, choiceIndex(after, "own-direction")); }, InputEdit::choice);
    // A range from Annex B (table B.1, the example's cell: 0.6–0.7), then one by hand.
    edit("phi1", [&](int i) { return *model.withAnnexChoice(i, AnnexChoice{"B.1", 3, 1}); }, InputEdit::annex);
    edit("phi2", [&](int i) { return model.withRanged(i, true); }, InputEdit::range);
    edit("phi2", [&](int i) { return model.withRangeText(i, QStringLiteral("0.6"), QStringLiteral("0.7")); }, InputEdit::low);
    edit("k1", [&](int i) { return model.withBasisNote(i, true, QStringLiteral("tape, 3 readings")); }, InputEdit::basis);

    QVERIFY(model.evaluation().ok());
    QVERIFY(model.input(model.indexOf("phi1")).basis.valid());
    QCOMPARE(model.input(model.indexOf("phi1")).loText, QStringLiteral("0.6"));
    QCOMPARE(model.input(model.indexOf("phi1")).hiText, QStringLiteral("0.7"));
    QCOMPARE(model.input(model.indexOf("k1")).basisNote, QStringLiteral("tape, 3 readings"));
    // Values at the ranges' midpoints: 42.69 km/h, as the example's case list shows.
    const double v1 = row1V1(1520, 1310, 0.65, 0.65, 3.2, 2.1, 0.28, 0.46);
    QVERIFY2(std::abs(output(model, "v1") - v1) < 1e-9 * v1, qPrintable(QStringLiteral("%1 %2").arg(output(model, "v1")).arg(v1)));
    QVERIFY(std::abs(v1 - 42.69) < 0.005);

    // Undo, one step at a time, each announced once; back to the defaults.
    QUndoStack* stack = doc.undoStack();
    QCOMPARE(stack->count(), 14);
    const FormModel defaults(model.form());
    while (stack->canUndo()) {
        changed.clear();
        stack->undo();
        QCOMPARE(changed.size(), 1);
    }
    for (int i = 0; i < model.inputCount(); ++i) {
        QCOMPARE(model.input(i).text, defaults.input(i).text);
        QCOMPARE(model.input(i).ranged, defaults.input(i).ranged);
        QCOMPARE(model.input(i).choice, defaults.input(i).choice);
        QVERIFY(!model.input(i).basis.valid());
    }
    // And redo all of it the same way.
    while (stack->canRedo()) {
        stack->redo();
    }
    QVERIFY(std::abs(output(model, "v1") - v1) < 1e-9 * v1);
    // A reset is one step, undone as one.
    doc.resetInputs(kFrontal);
    QCOMPARE(model.input(model.indexOf("m1")).text, defaults.input(model.indexOf("m1")).text);
    stack->undo();
    QCOMPARE(model.input(model.indexOf("m1")).text, QStringLiteral("1520"));
}

void TestModels::typingInOneFieldIsOneStep() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int m1 = model.indexOf("m1");
    const QString before = model.input(m1).text;
    for (const char* typed : {"1", "15", "152", "1520"}) {
        doc.editInput(kFrontal, m1, model.withText(m1, QString::fromLatin1(typed)), InputEdit::text, 7);
    }
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(model.input(m1).text, QStringLiteral("1520"));
    doc.undoStack()->undo();
    QCOMPARE(model.input(m1).text, before);
    // An invalid text is kept as typed, with the last valid value.
    doc.editInput(kFrontal, m1, model.withText(m1, QStringLiteral("15x")), InputEdit::text, 8);
    QVERIFY(!model.input(m1).valid());
    QVERIFY(!model.evaluation().current);
    QCOMPARE(model.input(m1).value.value, model.form().inputs[static_cast<std::size_t>(m1)].defaultValue);
}

void TestModels::uncertaintySetUpIsACommand() {
    CaseDocument doc;
    const QString form = QStringLiteral("throw-reconstruction");
    UncertaintyModel& set = doc.panel(form)->uncertainty;
    QSignalSpy changed(&doc, &CaseDocument::uncertaintyChanged);
    UncertaintyModel draft = set;
    draft.setKind(doc.panel(form)->model.indexOf("mu"), Distribution::Kind::Uniform);
    draft.samples = 5000;
    draft.kept = true;
    doc.editUncertainty(form, draft.state(), QString());
    QCOMPARE(changed.size(), 1);
    QVERIFY(set.state() == draft.state());
    doc.undoStack()->undo();
    QCOMPARE(changed.size(), 2);
    QCOMPARE(set.samples, std::uint64_t(20000));
    QVERIFY(!set.kept);
    doc.undoStack()->redo();
    QVERIFY(set.state() == draft.state());
}

QTEST_GUILESS_MAIN(TestModels)
#include "test_models.moc"
