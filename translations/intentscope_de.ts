<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>FeatureSeries</name>
    <message>
        <location filename="../widgets/replay/feature_series.cpp" line="+38"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>GS left</source>
        <translation>GS links</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GS right</source>
        <translation>GS rechts</translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <location filename="../widgets/export/figure_export.cpp" line="+29"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: Der Dateiname muss auf .png, .svg oder .pdf enden</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>%1: the figure is too small to draw</source>
        <translation>%1: Die Abbildung ist zu klein zum Zeichnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+43"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: width, height and dpi must be positive</source>
        <translation>%1: Breite, Höhe und dpi müssen positiv sein</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: this figure exports as PNG only</source>
        <translation>%1: Diese Abbildung lässt sich nur als PNG exportieren</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../widgets/mainwindow/language_menu.cpp" line="+17"/>
        <source>The language changes the next time Intentscope starts.</source>
        <translation>Die Sprache wechselt beim nächsten Start von Intentscope.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;System</source>
        <translation>&amp;System</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
</context>
<context>
    <name>ModelFiles</name>
    <message>
        <location filename="../widgets/intent/model_files.cpp" line="+36"/>
        <source>Cannot load the intention model %1:
%2</source>
        <translation>Das Intentionsmodell %1 kann nicht geladen werden:
%2</translation>
    </message>
</context>
<context>
    <name>ShortcutsDialog</name>
    <message>
        <location filename="../widgets/mainwindow/shortcuts_dialog.cpp" line="+52"/>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Menu</source>
        <translation>Menü</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortcut</source>
        <translation>Tastenkürzel</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::AnalysisController</name>
    <message>
        <location filename="../widgets/mainwindow/analysis_controller.cpp" line="+51"/>
        <source>Analysis</source>
        <translation>Analyse</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Evaluation finished: results in the Analysis dock</source>
        <translation>Auswertung abgeschlossen: Ergebnisse im Bereich „Analyse“</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot evaluate the study</source>
        <translation>Die Studie kann nicht ausgewertet werden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Evaluation cancelled</source>
        <translation>Auswertung abgebrochen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Comparison finished: results in the Analysis dock&apos;s Compare tab</source>
        <translation>Vergleich abgeschlossen: Ergebnisse im Reiter „Vergleich“ des Bereichs „Analyse“</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+92"/>
        <location line="+57"/>
        <source>Cannot compare</source>
        <translation>Vergleich nicht möglich</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Comparison cancelled</source>
        <translation>Vergleich abgebrochen</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+1"/>
        <source>the labels changed since</source>
        <translation>die Labels haben sich seitdem geändert</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Evaluate Study…</source>
        <translation>&amp;Studie auswerten…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Co&amp;mpare…</source>
        <translation>Ver&amp;gleichen…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Cancel Evaluation</source>
        <translation>Auswertung &amp;abbrechen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>E&amp;xport Report…</source>
        <translation>Bericht e&amp;xportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the report into</source>
        <translation>Bericht exportieren nach</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot export the report</source>
        <translation>Der Bericht kann nicht exportiert werden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot evaluate</source>
        <translation>Auswertung nicht möglich</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+37"/>
        <source>Open a study first (File → Open Study…).</source>
        <translation>Öffnen Sie zuerst eine Studie (Datei → Studie öffnen…).</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>there is no such model</source>
        <translation>dieses Modell gibt es nicht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>current model %1</source>
        <translation>aktuelles Modell %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>previous model %1</source>
        <translation>vorheriges Modell %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>model %1</source>
        <translation>Modell %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>labels as edited</source>
        <translation>Labels im aktuellen Bearbeitungsstand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>labels “%1”</source>
        <translation>Labels „%1“</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, users CV, Δt %1 s, %2</source>
        <translation>, users-Kreuzvalidierung, Δt %1 s, %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Side %1: %2</source>
        <translation>Seite %1: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comparing on %1…</source>
        <translation>Vergleich auf %1…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>side B of the comparison</source>
        <translation>Seite B des Vergleichs</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>users fold %1 of side B of the comparison</source>
        <translation>users-Fold %1 der Seite B des Vergleichs</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2 (%3 %)</source>
        <translation>%1: %2 (%3 %)</translation>
    </message>
    <message>
        <location line="-112"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Evaluate Study</source>
        <translation>Studie auswerten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Evaluating %1…</source>
        <translation>%1 wird ausgewertet…</translation>
    </message>
    <message>
        <location line="+132"/>
        <source>There are no results to export: Analysis → Evaluate Study… first.</source>
        <translation>Es gibt keine Ergebnisse zum Exportieren: zuerst Analyse → Studie auswerten….</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wrote %1 files to %2</source>
        <translation>%1 Dateien nach %2 geschrieben</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>users fold %1 of the evaluation (tested %2)</source>
        <translation>users-Fold %1 der Auswertung (getestet: %2)</translation>
    </message>
    <message>
        <location line="-207"/>
        <location line="+1"/>
        <source>the model changed since</source>
        <translation>das Modell hat sich seitdem geändert</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::AnalysisPanel</name>
    <message>
        <location filename="../widgets/analysis/analysis_panel.cpp" line="+26"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Click a cell to list the samples behind it; double-click a sample to replay it.</source>
        <translation>Klicken Sie auf eine Zelle, um die zugehörigen Samples aufzulisten; ein Doppelklick auf ein Sample spielt es ab.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Trial / hand</source>
        <translation>Durchgang / Hand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time span [s]</source>
        <translation>Zeitspanne [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Best score</source>
        <translation>Beste Bewertung</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Confusion matrix</source>
        <translation>Konfusionsmatrix</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Per class</source>
        <translation>Je Klasse</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Window size</source>
        <translation>Fenstergröße</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Earliness</source>
        <translation>Frühzeitigkeit</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Ablation</source>
        <translation>Ablation</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Hand-over</source>
        <translation>Übergabe</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>No evaluation yet: Analysis → Evaluate Study…</source>
        <translation>Noch keine Auswertung: Analyse → Studie auswerten…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2 participants, %3 trials, %4 segments; Δt %5 s, %6 rule; evaluated in %7 s</source>
        <translation>%1: %2 Versuchspersonen, %3 Durchgänge, %4 Segmente; Δt %5 s, Regel %6; ausgewertet in %7 s</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Analysis: %1</source>
        <translation>Analyse: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;b&gt;Stale:&lt;/b&gt; %1 — evaluate again for current results. %2</source>
        <translation>&lt;b&gt;Veraltet:&lt;/b&gt; %1 — werten Sie erneut aus, um aktuelle Ergebnisse zu erhalten. %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>true %1 → predicted %2: %3 samples, %4 % of the predicted samples of %1</source>
        <translation>tatsächlich %1 → vorhergesagt %2: %3 Samples, %4 % der vorhergesagten Samples von %1</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>Features</source>
        <translation>Merkmale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Validation</source>
        <translation>Validierung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F1 likelihood</source>
        <translation>F1 Likelihood</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. likelihood</source>
        <translation>Vorh. Likelihood</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F1 ratio</source>
        <translation>F1 Quotient</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. ratio</source>
        <translation>Vorh. Quotient</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pick↔place (ratio)</source>
        <translation>Greifen↔Ablegen (Quotient)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>&lt;p&gt;&lt;b&gt;Hand-over detection&lt;/b&gt; (all features, users folds): %1 of %2 hand-over trials detected (%3 %) — a correct Hand Over from the giving to the receiving hand before the transfer.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Übergabe-Erkennung&lt;/b&gt; (alle Merkmale, users-Folds): %1 von %2 Übergabe-Durchgängen erkannt (%3 %) — eine korrekt vorhergesagte Übergabe von der gebenden an die empfangende Hand, bevor das Objekt die Hand wechselt.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;p&gt;Lead before the transfer: median %1 s over the detected trials (range %2 – %3 s).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Vorlauf vor dem Handwechsel: Median %1 s über die erkannten Durchgänge (Spanne %2 – %3 s).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::CompareDialog</name>
    <message>
        <location filename="../widgets/analysis/compare_dialog.cpp" line="+29"/>
        <location line="+37"/>
        <location line="+46"/>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
    <message>
        <location line="-79"/>
        <source>A (before)</source>
        <translation>A (vorher)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>B (after)</source>
        <translation>B (nachher)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current model: %1</source>
        <translation>Aktuelles Modell: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Previous model: %1</source>
        <translation>Vorheriges Modell: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model file…</source>
        <translation>Modelldatei…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cross-validation of the labels as edited</source>
        <translation>Kreuzvalidierung der Labels im aktuellen Bearbeitungsstand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cross-validation of label version “%1”</source>
        <translation>Kreuzvalidierung der Label-Version „%1“</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Evaluate:</source>
        <translation>&amp;Auswerten:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Window Δt:</source>
        <translation>&amp;Fenster Δt:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scoring &amp;rule:</source>
        <translation>Bewertungs&amp;regel:</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Compare with model</source>
        <translation>Mit Modell vergleichen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Intention models (*.json)</source>
        <translation>Intentionsmodelle (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model file: %1</source>
        <translation>Modelldatei: %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Choose the model file of side %1.</source>
        <translation>Wählen Sie die Modelldatei der Seite %1.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ComparePanel</name>
    <message>
        <location filename="../widgets/analysis/compare_panel.cpp" line="+33"/>
        <source>Analysis → Compare… evaluates two models, label versions or settings on this study.</source>
        <translation>Analyse → Vergleichen… wertet zwei Modelle, Label-Versionen oder Einstellungen auf dieser Studie aus.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Per class</source>
        <translation>Je Klasse</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Confusion matrices</source>
        <translation>Konfusionsmatrizen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Trial / hand</source>
        <translation>Durchgang / Hand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time span [s]</source>
        <translation>Zeitspanne [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>True</source>
        <translation>Tatsächlich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>A predicted</source>
        <translation>A vorhergesagt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>B predicted</source>
        <translation>B vorhergesagt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Changed samples</source>
        <translation>Geänderte Samples</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&lt;b&gt;A&lt;/b&gt;: %1 — macro F1 %2 %, predictability %3 %&lt;br&gt;&lt;b&gt;B&lt;/b&gt;: %4 — macro F1 %5 %, predictability %6 %&lt;br&gt;%7 samples in both; %8 changed their prediction: %9 now right (fixed), %10 now wrong (broken).</source>
        <translation>&lt;b&gt;A&lt;/b&gt;: %1 — Makro-F1 %2 %, Vorhersagbarkeit %3 %&lt;br&gt;&lt;b&gt;B&lt;/b&gt;: %4 — Makro-F1 %5 %, Vorhersagbarkeit %6 %&lt;br&gt;%7 Samples in beiden; %8 mit geänderter Vorhersage: %9 jetzt richtig (behoben), %10 jetzt falsch (verschlechtert).</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F1 A [%]</source>
        <translation>F1 A [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F1 B [%]</source>
        <translation>F1 B [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ΔF1</source>
        <translation>ΔF1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pred. A [%]</source>
        <translation>Vorh. A [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. B [%]</source>
        <translation>Vorh. B [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ΔPred.</source>
        <translation>ΔVorh.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <location line="-57"/>
        <source>&lt;b&gt;Stale:&lt;/b&gt; %1 — compare again for current results.&lt;br&gt;%2</source>
        <translation>&lt;b&gt;Veraltet:&lt;/b&gt; %1 — vergleichen Sie erneut, um aktuelle Ergebnisse zu erhalten.&lt;br&gt;%2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::CompareRunner</name>
    <message>
        <location filename="../widgets/analysis/compare_runner.cpp" line="+34"/>
        <source>%1: features</source>
        <translation>%1: Merkmale</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: testing the model</source>
        <translation>%1: das Modell wird getestet</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::EvaluateDialog</name>
    <message>
        <location filename="../widgets/analysis/evaluate_dialog.cpp" line="+23"/>
        <source>Evaluate Study</source>
        <translation>Studie auswerten</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Always evaluated: the confusion matrix, per-class scores, window sweep, earliness and hand-over come from all features with users folds</source>
        <translation>Wird immer ausgewertet: Konfusionsmatrix, Kennzahlen je Klasse, Variation der Fenstergröße, Frühzeitigkeit und Übergabe stammen aus allen Merkmalen mit users-Folds</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Feature sets:</source>
        <translation>Merkmalssätze:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>users and hands</source>
        <translation>users und hands</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>users (%1 folds across participants)</source>
        <translation>users (%1 Folds über die Versuchspersonen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hands (train on one, test on the other)</source>
        <translation>hands (auf einer Hand trainieren, auf der anderen testen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation:</source>
        <translation>Validierung:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Window Δt:</source>
        <translation>Fenster Δt:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Log-likelihood threshold:</source>
        <translation>Log-Likelihood-Schwelle:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The rule the results lead with; the ablation shows both</source>
        <translation>Die Regel der Hauptergebnisse; die Ablation zeigt beide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scoring rule:</source>
        <translation>Bewertungsregel:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>AOI geometry:</source>
        <translation>AOI-Geometrie:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window-size sweep (0.15–1.2 s)</source>
        <translation>Variation der Fenstergröße (0,15–1,2 s)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Evaluate</source>
        <translation>Auswerten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Runs what intentscope-cli evaluate runs, on the labels as edited.</source>
        <translation>Führt dasselbe aus wie intentscope-cli evaluate, mit den Labels im aktuellen Bearbeitungsstand.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::EvaluationRunner</name>
    <message>
        <location filename="../widgets/analysis/evaluation_runner.cpp" line="+20"/>
        <source>computing features: %1 of %2 trials</source>
        <translation>Merkmale werden berechnet: %1 von %2 Durchgängen</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%1: training %n fold(s)</source>
        <translation>
            <numerusform>%1: %n Fold wird trainiert</numerusform>
            <numerusform>%1: %n Folds werden trainiert</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: testing</source>
        <translation>%1: Test läuft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: fold %2 of %3 tested (%4)</source>
        <translation>%1: Fold %2 von %3 getestet (%4)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>window %1 s tested</source>
        <translation>Fenster %1 s getestet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fixation baseline compared</source>
        <translation>Fixations-Baseline verglichen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>hand-over detection done</source>
        <translation>Übergabe-Erkennung abgeschlossen</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureController</name>
    <message>
        <location filename="../widgets/mainwindow/figure_controller.cpp" line="+25"/>
        <source>Export Figure…</source>
        <translation>Abbildung exportieren…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Export &amp;Figure…</source>
        <translation>&amp;Abbildung exportieren…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Timelines (as shown)</source>
        <translation>Zeitverläufe (wie angezeigt)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D view (current frame)</source>
        <translation>3D-Ansicht (aktuelles Bild)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the 3D view cannot render %2 pixels wide</source>
        <translation>%1: Die 3D-Ansicht kann nicht %2 Pixel breit rendern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureExportDialog</name>
    <message>
        <location filename="../widgets/export/figure_export_dialog.cpp" line="+34"/>
        <location line="+158"/>
        <location line="+27"/>
        <source>Export Figure</source>
        <translation>Abbildung exportieren</translation>
    </message>
    <message>
        <location line="-178"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+5"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>as the figure needs</source>
        <translation>wie die Abbildung es braucht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One column</source>
        <translation>Einspaltig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Two columns</source>
        <translation>Zweispaltig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IEEE one column: 88.9 mm (3.5 in)</source>
        <translation>IEEE einspaltig: 88,9 mm (3,5 in)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IEEE two columns: 181.9 mm (7.16 in)</source>
        <translation>IEEE zweispaltig: 181,9 mm (7,16 in)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Also write the data it draws as CSV (same name, .csv)</source>
        <translation>Auch die gezeichneten Daten als CSV schreiben (gleicher Name, .csv)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Figure:</source>
        <translation>&amp;Abbildung:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;File:</source>
        <translation>&amp;Datei:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F&amp;ormat:</source>
        <translation>F&amp;ormat:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Width:</source>
        <translation>&amp;Breite:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Height:</source>
        <translation>&amp;Höhe:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Resolution:</source>
        <translation>&amp;Auflösung:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>PNG image</source>
        <translation>PNG-Bild</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SVG (vector)</source>
        <translation>SVG (Vektor)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF (vector, for LaTeX)</source>
        <translation>PDF (Vektor, für LaTeX)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1 × %2 pixels</source>
        <translation>%1 × %2 Pixel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 pixels wide</source>
        <translation>%1 Pixel breit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vector graphics, text kept as text</source>
        <translation>Vektorgrafik, Text bleibt Text</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SVG image (*.svg)</source>
        <translation>SVG-Bild (*.svg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF document (*.pdf)</source>
        <translation>PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No figure to export.</source>
        <translation>Keine Abbildung zum Exportieren.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a file to export to.</source>
        <translation>Wählen Sie eine Datei für den Export.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureView</name>
    <message>
        <location filename="../widgets/analysis/figure_view.cpp" line="+22"/>
        <source>Export Figure…</source>
        <translation>Abbildung exportieren…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>There is no figure to export.</source>
        <translation>Es gibt keine Abbildung zum Exportieren.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::HandSelector</name>
    <message>
        <location filename="../widgets/replay/hand_selector.cpp" line="+17"/>
        <source>Acting</source>
        <translation>Handelnd</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The hand whose TPA, GS, log-likelihoods and predicted paths are shown. Acting: the hand of the labeled segment under the time cursor, else the block&apos;s picking hand.</source>
        <translation>Die Hand, deren TPA, GS, Log-Likelihoods und vorhergesagte Pfade gezeigt werden. Handelnd: die Hand des markierten Segments unter dem Zeitcursor, sonst die greifende Hand des Blocks.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Hand:</source>
        <translation>&amp;Hand:</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Acting (left)</source>
        <translation>Handelnd (links)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Acting (right)</source>
        <translation>Handelnd (rechts)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ImportDialog</name>
    <message>
        <location filename="../widgets/study/import_dialog.cpp" line="+55"/>
        <source>Import Recording</source>
        <translation>Aufzeichnung importieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HOT3D / Project Aria recording (folder)</source>
        <translation>HOT3D-/Project-Aria-Aufzeichnung (Ordner)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV logs through a mapping file (JSON)</source>
        <translation>CSV-Protokolle über eine Zuordnungsdatei (JSON)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HOT3D options</source>
        <translation>HOT3D-Optionen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>DVT-S (default)</source>
        <translation>DVT-S (Standard)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DVT-L</source>
        <translation>DVT-L</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Replace an existing study there</source>
        <translation>Eine dort vorhandene Studie ersetzen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Personalized when present, else general</source>
        <translation>Personalisiert, falls vorhanden, sonst allgemein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Personalized</source>
        <translation>Personalisiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Derive from the closed-loop trajectory</source>
        <translation>Aus der Closed-Loop-Trajektorie ableiten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>device time − time code, ns</source>
        <translation>Gerätezeit − Timecode, ns</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Aligned: z up, the wearer facing +y</source>
        <translation>Ausgerichtet: z nach oben, Träger blickt in +y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>HOT3D&apos;s world unchanged</source>
        <translation>HOT3D-Welt unverändert</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>NAME=SX,SY,SZ (m), one object per line, e.g. coffee_pot=0.16,0.16,0.22</source>
        <translation>NAME=SX,SY,SZ (m), ein Objekt pro Zeile, z. B. coffee_pot=0.16,0.16,0.22</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boxes of objects that have no mesh in the object library, in the object&apos;s frame, centred at its origin. Without one such an object is left out of the scene (the import summary says which).</source>
        <translation>Quader für Objekte ohne Mesh in der Objektbibliothek, im Koordinatensystem des Objekts, um seinen Ursprung zentriert. Ohne einen solchen bleibt das Objekt außerhalb der Szene (die Importübersicht nennt es).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>SX,SY,SZ (m) for every other object without a mesh; empty: none</source>
        <translation>SX,SY,SZ (m) für jedes andere Objekt ohne Mesh; leer: keiner</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>names, separated by commas; empty: every object that moves</source>
        <translation>Namen, durch Kommas getrennt; leer: jedes Objekt, das sich bewegt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NAME=CX,CY,CZ,SX,SY,SZ (m, HOT3D world), one region per line</source>
        <translation>NAME=CX,CY,CZ,SX,SY,SZ (m, HOT3D-Welt), eine Region pro Zeile</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Axis-aligned boxes in HOT3D&apos;s world coordinates where objects are put down: the placeables. Without a region place intentions are not estimated.</source>
        <translation>Achsenparallele Quader in HOT3D-Weltkoordinaten, in denen Objekte abgestellt werden: die Ablageorte. Ohne eine Region werden keine Ablege-Intentionen geschätzt.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Aria device:</source>
        <translation>Aria-Gerät:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eye gaze:</source>
        <translation>Blickrichtung:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clock offset:</source>
        <translation>Uhrenversatz:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World frame:</source>
        <translation>Weltkoordinaten:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Object boxes:</source>
        <translation>Objektquader:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Default object box:</source>
        <translation>Standard-Objektquader:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pickable objects:</source>
        <translation>Greifbare Objekte:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place regions:</source>
        <translation>Ablageregionen:</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Source:</source>
        <translation>Quelle:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Study folder to write:</source>
        <translation>Ziel-Studienordner:</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Clock offset</source>
        <translation>Uhrenversatz</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Object boxes, line %1</source>
        <translation>Objektquader, Zeile %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Default object box</source>
        <translation>Standard-Objektquader</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Place regions, line %1</source>
        <translation>Ablageregionen, Zeile %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Choose the recording folder or the mapping file to import.</source>
        <translation>Wählen Sie den Aufnahmeordner oder die Zuordnungsdatei für den Import.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose the study folder to write.</source>
        <translation>Wählen Sie den Studienordner, der geschrieben werden soll.</translation>
    </message>
    <message>
        <location line="-111"/>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>HOT3D recording folder</source>
        <translation>HOT3D-Aufzeichnungsordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mapping file</source>
        <translation>Zuordnungsdatei</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mapping (*.json)</source>
        <translation>Zuordnung (*.json)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Study folder to write</source>
        <translation>Ziel-Studienordner</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelController</name>
    <message>
        <location filename="../widgets/mainwindow/label_controller.cpp" line="+38"/>
        <location line="+145"/>
        <source>Cannot save labels</source>
        <translation>Labels können nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="-140"/>
        <source>&amp;Save Labels</source>
        <translation>Labels &amp;speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Labels &amp;As…</source>
        <translation>Labels speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Labels As &amp;Version…</source>
        <translation>Labels als &amp;Version speichern…</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Cannot open label version</source>
        <translation>Label-Version kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Editing the labels of %1</source>
        <translation>Die Labels von %1 werden bearbeitet</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+19"/>
        <source>Cannot restore autosaved labels</source>
        <translation>Automatisch gesicherte Labels können nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>Restore autosaved labels?</source>
        <translation>Automatisch gesicherte Labels wiederherstellen?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Labels of this study were autosaved at %1 but never saved — Intentscope may have stopped unexpectedly. Restore them (you can still undo), or discard them?</source>
        <translation>Labels dieser Studie wurden am %1 automatisch gesichert, aber nie gespeichert — Intentscope wurde möglicherweise unerwartet beendet. Möchten Sie sie wiederherstellen (das lässt sich rückgängig machen) oder verwerfen?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Restore</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Restored the autosaved labels (%1)</source>
        <translation>Automatisch gesicherte Labels wiederhergestellt (%1)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Unsaved labels</source>
        <translation>Ungespeicherte Labels</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The labels have unsaved changes. Save them first?</source>
        <translation>Die Labels enthalten ungespeicherte Änderungen. Möchten Sie sie zuerst speichern?</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The study&apos;s folder is read-only: choose where to save the labels</source>
        <translation>Der Ordner der Studie ist schreibgeschützt: Wählen Sie, wo die Labels gespeichert werden sollen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is in a read-only folder; use File → Save Labels As…</source>
        <translation>%1 liegt in einem schreibgeschützten Ordner; verwenden Sie Datei → Labels speichern unter…</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+7"/>
        <source>Labels saved to %1</source>
        <translation>Labels in %1 gespeichert</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save labels as</source>
        <translation>Labels speichern unter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Labels CSV (*.csv)</source>
        <translation>Labels-CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+8"/>
        <source>Cannot save label version</source>
        <translation>Label-Version kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>&quot;%1&quot; cannot name a version: %2</source>
        <translation>„%1“ ist kein gültiger Versionsname: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Labels saved as version %1 (%2)</source>
        <translation>Labels als Version %1 gespeichert (%2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save labels as version</source>
        <translation>Labels als Version speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version name (letters, digits, - _ .):</source>
        <translation>Versionsname (Buchstaben, Ziffern, - _ .):</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelDocument</name>
    <message>
        <location filename="../widgets/labeling/label_document.cpp" line="+34"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pick</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place</source>
        <translation>Ablegen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>trial exists</source>
        <translation>Durchgang vorhanden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>start before end</source>
        <translation>Anfang vor Ende</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>inside trial</source>
        <translation>innerhalb des Durchgangs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>target exists</source>
        <translation>Ziel vorhanden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>target fits phase</source>
        <translation>Ziel passt zur Phase</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no overlap</source>
        <translation>keine Überlappung</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>no trial &quot;%1&quot; in the study</source>
        <translation>kein Durchgang „%1“ in der Studie</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>end %1 s is not after start %2 s</source>
        <translation>Ende %1 s liegt nicht nach dem Anfang %2 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>start %1 s is before the trial&apos;s first frame at %2 s</source>
        <translation>Anfang %1 s liegt vor dem ersten Bild des Durchgangs bei %2 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>end %1 s is after the trial&apos;s last frame at %2 s</source>
        <translation>Ende %1 s liegt nach dem letzten Bild des Durchgangs bei %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no object &quot;%1&quot; in the scene</source>
        <translation>kein Objekt „%1“ in der Szene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 cannot be picked by the %2 hand: a pickable object is needed</source>
        <translation>%1 kann nicht von der Hand %2 gegriffen werden: Ein greifbares Objekt ist nötig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is no place for the %2 hand: a placeable object or the other hand&apos;s gripper is needed</source>
        <translation>%1 ist kein Ablageort für die Hand %2: Ein Ablageort oder der Greifer der anderen Hand ist nötig</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>overlaps the %1 of %2 [%3 s, %4 s]</source>
        <translation>überlappt das %1 von %2 [%3 s, %4 s]</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 %2 %3: %4 — %5</source>
        <translation>%1 %2 %3: %4 — %5</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>no study is open</source>
        <translation>keine Studie geöffnet</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelStore</name>
    <message>
        <location filename="../widgets/labeling/label_store.cpp" line="+92"/>
        <source>No study is open, so there are no labels to save.</source>
        <translation>Keine Studie geöffnet, daher gibt es keine Labels zu speichern.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No file was given to save the labels to.</source>
        <translation>Es wurde keine Datei angegeben, in der die Labels gespeichert werden sollen.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot save the labels to %1: %2</source>
        <translation>Die Labels können nicht in %1 gespeichert werden: %2</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Cannot autosave the labels to %1: %2</source>
        <translation>Die Labels können nicht automatisch in %1 gesichert werden: %2</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>The autosaved labels %1 cannot be checked: no study is open.</source>
        <translation>Die automatisch gesicherten Labels %1 können nicht geprüft werden: keine Studie geöffnet.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The autosaved labels %1 cannot be restored: %2</source>
        <translation>Die automatisch gesicherten Labels %1 können nicht wiederhergestellt werden: %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>There are no autosaved labels to restore.</source>
        <translation>Es gibt keine automatisch gesicherten Labels zum Wiederherstellen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore Autosaved Labels</source>
        <translation>Automatisch gesicherte Labels wiederherstellen</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+61"/>
        <source>Intentscope</source>
        <translation>Intentscope</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Timelines</source>
        <translation>Zeitverläufe</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;labels as opened&gt;</source>
        <translation>&lt;Labels beim Öffnen&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit History</source>
        <translation>Bearbeitungsverlauf</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>3D view unavailable</source>
        <translation>3D-Ansicht nicht verfügbar</translation>
    </message>
    <message>
        <location line="+65"/>
        <location line="+220"/>
        <location line="+34"/>
        <source>Cannot open study</source>
        <translation>Studie kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="-246"/>
        <source>Open a study with File → Open Study…</source>
        <translation>Öffnen Sie eine Studie mit Datei → Studie öffnen…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open Study…</source>
        <translation>Studie ö&amp;ffnen…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;Demo Study</source>
        <translation>&amp;Demo-Studie öffnen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Import Recording…</source>
        <translation>&amp;Aufzeichnung importieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Load &amp;Gripper Mesh…</source>
        <translation>&amp;Greifer-Mesh laden…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use &amp;Built-in Gripper Mesh</source>
        <translation>&amp;Eingebautes Greifer-Mesh verwenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save &amp;Screenshot…</source>
        <translation>B&amp;ildschirmfoto speichern…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Participant&apos;s-Eye View</source>
        <translation>Sicht der &amp;Versuchsperson</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Frame All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Reset Camera</source>
        <translation>Kamera &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Model</source>
        <translation>&amp;Modell</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Analysis</source>
        <translation>A&amp;nalyse</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Playback</source>
        <translation>&amp;Wiedergabe</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;About Intentscope</source>
        <translation>&amp;Über Intentscope</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Intentscope</source>
        <translation>Über Intentscope</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intentscope %1
Intention estimation from gaze and hand motion.</source>
        <translation>Intentscope %1
Intentionsschätzung aus Blick und Handbewegung.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Labels</source>
        <translation>&amp;Labels</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Play / Pause</source>
        <translation>Wiedergabe / Pause</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Next Frame</source>
        <translation>Nächstes Bild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous Frame</source>
        <translation>Vorheriges Bild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forward 100 ms</source>
        <translation>100 ms vor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back 100 ms</source>
        <translation>100 ms zurück</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trial Start</source>
        <translation>Anfang des Durchgangs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trial End</source>
        <translation>Ende des Durchgangs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Faster</source>
        <translation>Schneller</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slower</source>
        <translation>Langsamer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real Time (1×)</source>
        <translation>Echtzeit (1×)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 (not found)</source>
        <translation>%1 (nicht gefunden)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear Recent</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open study directory</source>
        <translation>Studienverzeichnis öffnen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Load gripper mesh</source>
        <translation>Greifer-Mesh laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Meshes (*.obj *.stl *.STL *.dae *.gltf *.glb);;All files (*)</source>
        <translation>Meshes (*.obj *.stl *.STL *.dae *.gltf *.glb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the import of %1</source>
        <translation>%1 (Import)</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+9"/>
        <source>the demo study</source>
        <translation>die Demo-Studie</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+10"/>
        <source>Loading %1…</source>
        <translation>%1 wird geladen…</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1[*] — Intentscope</source>
        <translation>%1[*] — Intentscope</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Opened %1 (%2 trials)</source>
        <translation>%1 geöffnet (%2 Durchgänge)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1; scored with the intention model %2</source>
        <translation>%1; bewertet mit dem Intentionsmodell %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Unknown trial</source>
        <translation>Unbekannter Durchgang</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The open study has no trial &quot;%1&quot;.</source>
        <translation>Die geöffnete Studie hat keinen Durchgang „%1“.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Gripper mesh: %1</source>
        <translation>Greifer-Mesh: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot load gripper mesh</source>
        <translation>Greifer-Mesh kann nicht geladen werden</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Cannot save screenshot</source>
        <translation>Bildschirmfoto kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cannot write the image %1</source>
        <translation>Das Bild %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>computing features of %1…</source>
        <translation>Merkmale von %1 werden berechnet…</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ModelController</name>
    <message>
        <location filename="../widgets/mainwindow/model_controller.cpp" line="+43"/>
        <source>Intention model trained and saved as %1</source>
        <translation>Intentionsmodell trainiert und als %1 gespeichert</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>training failed — see the error message</source>
        <translation>Training fehlgeschlagen — siehe Fehlermeldung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training failed</source>
        <translation>Training fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Load Model…</source>
        <translation>Modell &amp;laden…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Load intention model</source>
        <translation>Intentionsmodell laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intention models (*.json);;All files (*)</source>
        <translation>Intentionsmodelle (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Train on This Study</source>
        <translation>Auf dieser Studie &amp;trainieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Cancel Training</source>
        <translation>Training &amp;abbrechen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model &amp;Info…</source>
        <translation>Modell&amp;info…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save Model As…</source>
        <translation>Modell &amp;speichern unter…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save intention model</source>
        <translation>Intentionsmodell speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intention model (*.json)</source>
        <translation>Intentionsmodell (*.json)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Unload Model</source>
        <translation>Modell &amp;entladen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Intention model: %1</source>
        <translation>Intentionsmodell: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot load intention model</source>
        <translation>Intentionsmodell kann nicht geladen werden</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Scores of %1</source>
        <translation>Bewertungen: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot train a model</source>
        <translation>Kein Modell trainierbar</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a study first (File → Open Study…).</source>
        <translation>Öffnen Sie zuerst eine Studie (Datei → Studie öffnen…).</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>No model of the demo study yet: Model → Train on This Study trains one.</source>
        <translation>Noch kein Modell der Demo-Studie: Modell → Auf dieser Studie trainieren erstellt eines.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the demo study</source>
        <translation>die Demo-Studie</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Training</source>
        <translation>Training</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Training on %1…</source>
        <translation>Training auf %1…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>training a model of %1…</source>
        <translation>ein Modell von %1 wird trainiert…</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+3"/>
        <source>Training on %1: %2</source>
        <translation>Training auf %1: %2</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>training a model of %1 — %2</source>
        <translation>ein Modell von %1 wird trainiert — %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>training cancelled — Model → Train on This Study starts it again</source>
        <translation>Training abgebrochen — Modell → Auf dieser Studie trainieren startet es erneut</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training cancelled</source>
        <translation>Training abgebrochen</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+6"/>
        <source>Cannot save the model</source>
        <translation>Modell kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>No intention model is loaded.</source>
        <translation>Es ist kein Intentionsmodell geladen.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Intention model saved to %1</source>
        <translation>Intentionsmodell in %1 gespeichert</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>No intention model. Load one (Model → Load Model…) or train one on the open study (Model → Train on This Study).</source>
        <translation>Kein Intentionsmodell. Laden Sie eines (Modell → Modell laden…) oder trainieren Sie eines auf der offenen Studie (Modell → Auf dieser Studie trainieren).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File: %1</source>
        <translation>Datei: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: trained here (Model → Train on This Study)</source>
        <translation>Herkunft: hier trainiert (Modell → Auf dieser Studie trainieren)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: loaded from this file</source>
        <translation>Herkunft: aus dieser Datei geladen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: the demo study&apos;s model, trained once and kept in this file</source>
        <translation>Herkunft: das Modell der Demo-Studie, einmal trainiert und in dieser Datei aufbewahrt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: a fold of the evaluation in the Analysis dock (not saved)</source>
        <translation>Herkunft: ein Fold der Auswertung im Bereich „Analyse“ (nicht gespeichert)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Study: %1</source>
        <translation>Studie: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Participants: %1</source>
        <translation>Versuchspersonen: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hands: %1</source>
        <translation>Hände: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trained: %1</source>
        <translation>Trainiert: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Labels: not recorded</source>
        <translation>Labels: nicht erfasst</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Labels: the default labels (derived from the trigger)</source>
        <translation>Labels: die Standard-Labels (aus dem Trigger abgeleitet)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Labels: %1 (%2), SHA-256 %3%4</source>
        <translation>Labels: %1 (%2), SHA-256 %3%4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, with unsaved edits</source>
        <translation>, mit ungespeicherten Änderungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Features: %1 · window %2 s · scoring %3 · AOI shapes %4</source>
        <translation>Merkmale: %1 · Fenster %2 s · Bewertung %3 · AOI-Formen %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>converged</source>
        <translation>konvergiert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not converged</source>
        <translation>nicht konvergiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick model: sequences %1, EM iterations %2, %3</source>
        <translation>Greifmodell: Sequenzen %1, EM-Iterationen %2, %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place model: sequences %1, EM iterations %2, %3</source>
        <translation>Ablegemodell: Sequenzen %1, EM-Iterationen %2, %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Engine version: %1</source>
        <translation>Engine-Version: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Intention model</source>
        <translation>Intentionsmodell</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ModelTrainer</name>
    <message>
        <location filename="../widgets/intent/model_trainer.cpp" line="+24"/>
        <source>computing features: %1 of %2 trials</source>
        <translation>Merkmale werden berechnet: %1 von %2 Durchgängen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>fitting the pick and place models…</source>
        <translation>Greif- und Ablegemodelle werden angepasst…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Cannot train a model on %1:
%2</source>
        <translation>Auf %1 kann kein Modell trainiert werden:
%2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::PlaybackBar</name>
    <message>
        <location filename="../widgets/playback/playback_bar.cpp" line="+54"/>
        <source>Play / pause (Space)</source>
        <translation>Wiedergabe / Pause (Leertaste)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Replay speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ReplaySession</name>
    <message>
        <location filename="../widgets/replay/replay_session.cpp" line="+163"/>
        <source>no trial selected</source>
        <translation>kein Durchgang ausgewählt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>scoring %1…</source>
        <translation>%1 wird bewertet…</translation>
    </message>
    <message>
        <location line="-20"/>
        <location line="+22"/>
        <source>computing features of %1…</source>
        <translation>Merkmale von %1 werden berechnet…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no intention model: Model → Load Model… or Train on This Study</source>
        <translation>kein Intentionsmodell: Modell → Modell laden… oder Auf dieser Studie trainieren</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SceneView</name>
    <message>
        <location filename="../widgets/sceneview/scene_view.cpp" line="+138"/>
        <location line="+43"/>
        <location line="+131"/>
        <source>OpenGL: cannot create a context for the 3D view</source>
        <translation>OpenGL: für die 3D-Ansicht lässt sich kein Kontext erzeugen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>OpenGL 3.3 core is not available (got %1.%2)</source>
        <translation>OpenGL 3.3 Core ist nicht verfügbar (erhalten: %1.%2)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>OpenGL: cannot create the gaze footprint buffer (GL_R32F)</source>
        <translation>OpenGL: der Puffer für den Blickfleck (GL_R32F) kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>OpenGL: shader %1 failed to build: %2</source>
        <translation>OpenGL: Shader %1 lässt sich nicht bauen: %2</translation>
    </message>
    <message>
        <location line="+339"/>
        <source>left hand</source>
        <translation>linke Hand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right hand</source>
        <translation>rechte Hand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>AOI %1 %2</source>
        <translation>AOI %1 %2</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>%1   t = %2 s   frame %3%4%5</source>
        <translation>%1   t = %2 s   Bild %3%4%5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>   gaze invalid</source>
        <translation>   Blick ungültig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>   (participant&apos;s eye)</source>
        <translation>   (Auge der Versuchsperson)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SegmentModel</name>
    <message>
        <location filename="../widgets/timeline/segment_model.cpp" line="+42"/>
        <source>pick %1 (left hand)</source>
        <translation>Greifen %1 (linke Hand)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pick %1 (right hand)</source>
        <translation>Greifen %1 (rechte Hand)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place %1 (left hand)</source>
        <translation>Ablegen %1 (linke Hand)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place %1 (right hand)</source>
        <translation>Ablegen %1 (rechte Hand)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SegmentTrack</name>
    <message>
        <location filename="../widgets/labeling/segment_actions.cpp" line="+28"/>
        <source>Next Segment</source>
        <translation>Nächstes Segment</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous Segment</source>
        <translation>Vorheriges Segment</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark Start of New Segment</source>
        <translation>Anfang eines neuen Segments markieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mark End and Create Segment</source>
        <translation>Ende markieren und Segment anlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move Start to Cursor</source>
        <translation>Anfang zum Zeitcursor verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move End to Cursor</source>
        <translation>Ende zum Zeitcursor verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment to Cursor</source>
        <translation>Segment zum Cursor verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment One Frame Earlier</source>
        <translation>Segment ein Bild früher</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment One Frame Later</source>
        <translation>Segment ein Bild später</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment 10 Frames Earlier</source>
        <translation>Segment 10 Bilder früher</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment 10 Frames Later</source>
        <translation>Segment 10 Bilder später</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change Target…</source>
        <translation>Ziel ändern…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch Pick / Place</source>
        <translation>Greifen / Ablegen umschalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move to Other Hand</source>
        <translation>Zur anderen Hand verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Split at Cursor</source>
        <translation>Am Zeitcursor teilen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Merge with Neighbour</source>
        <translation>Mit Nachbarsegment zusammenführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete Segment</source>
        <translation>Segment löschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancel Drag or Mark</source>
        <translation>Ziehen oder Markierung abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/labeling/segment_track.cpp" line="+33"/>
        <source>frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trigger press</source>
        <translation>Trigger gedrückt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trigger release</source>
        <translation>Trigger losgelassen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gaze on target</source>
        <translation>Blick auf Ziel</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pick</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place</source>
        <translation>Ablegen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Labeled segments: drag a boundary or a segment, drag on an empty stretch to create one (hold Shift to snap to frames only); right click for the edits</source>
        <translation>Markierte Segmente: eine Grenze oder ein Segment ziehen, auf einer leeren Strecke ziehen, um ein Segment anzulegen (mit gedrückter Umschalttaste nur am Bildraster einrasten); Rechtsklick für die Bearbeitungsbefehle</translation>
    </message>
    <message>
        <location line="+148"/>
        <source>%1: not possible here</source>
        <translation>%1: hier nicht möglich</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 refused: %2</source>
        <translation>„%1“ abgelehnt: %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Select a segment first (click it, or Tab)</source>
        <translation>Wählen Sie zuerst ein Segment aus (anklicken oder Tab)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Delete segment</source>
        <translation>Segment löschen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Split refused: the cursor (%1 s) is not inside the selected segment</source>
        <translation>Teilen abgelehnt: Der Zeitcursor (%1 s) liegt nicht im ausgewählten Segment</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Split segment</source>
        <translation>Segment teilen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merge refused: the selected segment&apos;s hand has no other segment</source>
        <translation>Zusammenführen abgelehnt: Die Hand des ausgewählten Segments hat kein weiteres Segment</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merge segments</source>
        <translation>Segmente zusammenführen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change phase</source>
        <translation>Phase wechseln</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Move segment to the other hand</source>
        <translation>Segment zur anderen Hand verschieben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change target</source>
        <translation>Ziel ändern</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Target of the %1</source>
        <translation>Ziel beim %1</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Mark the start with I first</source>
        <translation>Markieren Sie zuerst den Anfang mit I</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+178"/>
        <source>Create segment</source>
        <translation>Segment anlegen</translation>
    </message>
    <message>
        <location line="-171"/>
        <location line="+7"/>
        <location line="+169"/>
        <source>Move boundary</source>
        <translation>Grenze verschieben</translation>
    </message>
    <message>
        <location line="-160"/>
        <location line="+19"/>
        <location line="+141"/>
        <source>Move segment</source>
        <translation>Segment verschieben</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>in</source>
        <translation>Anfang</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyBrowser</name>
    <message>
        <location filename="../widgets/study/study_browser.cpp" line="+45"/>
        <source>The label set being edited: the study&apos;s labels.csv or a version saved with File → Save Labels As Version… (labels/&lt;name&gt;.csv). Training records it.</source>
        <translation>Der Label-Satz, der bearbeitet wird: die labels.csv der Studie oder eine mit Datei → Labels als Version speichern… gespeicherte Version (labels/&lt;name&gt;.csv). Das Training hält fest, welcher es ist.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Labels:</source>
        <translation>Lab&amp;els:</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>&lt;i&gt;This study&apos;s import record cannot be read:&lt;/i&gt; %1</source>
        <translation>&lt;i&gt;Der Importvermerk dieser Studie ist nicht lesbar:&lt;/i&gt; %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a HOT3D / Project Aria recording</source>
        <translation>einer HOT3D-/Project-Aria-Aufnahme</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV logs through a mapping file</source>
        <translation>CSV-Protokollen über eine Zuordnungsdatei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Imported from %1.</source>
        <translation>Importiert aus %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;Its labels are derived&lt;/b&gt; from the data by a rule, not recorded; the label version “derived” keeps them.</source>
        <translation>&lt;b&gt;Ihre Labels sind abgeleitet&lt;/b&gt;: nach einer Regel aus den Daten, nicht aufgezeichnet; die Label-Version „derived“ bewahrt sie.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>labels.csv has been changed since the import.</source>
        <translation>labels.csv wurde seit dem Import geändert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Its labels are the recording&apos;s own.</source>
        <translation>Ihre Labels stammen aus der Aufnahme selbst.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: %1
Imported: %2 (engine %3)</source>
        <translation>Quelle: %1
Importiert: %2 (Engine %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rule: %1</source>
        <translation>Regel: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Import summary (%n line(s))</source>
        <translation>
            <numerusform>Importübersicht (%n Zeile)</numerusform>
            <numerusform>Importübersicht (%n Zeilen)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No study open (File → Open Study…)</source>
        <translation>Keine Studie geöffnet (Datei → Studie öffnen…)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 participants, %3 trials, %4 Hz</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: %2 Versuchspersonen, %3 Durchgänge, %4 Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;br&gt;&lt;i&gt;No placeable object in the scene: place intentions are not estimated.&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;i&gt;Kein Ablageort in der Szene: Ablegeintentionen werden nicht geschätzt.&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyLoader</name>
    <message>
        <location filename="../widgets/study/study_loader.cpp" line="+18"/>
        <source>Cannot open the study %1:
%2</source>
        <translation>Die Studie %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reading the recording</source>
        <translation>Aufzeichnung wird gelesen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aligning the streams onto frames</source>
        <translation>Datenströme werden auf Frames ausgerichtet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deriving grasps and segments</source>
        <translation>Griffe und Segmente werden abgeleitet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writing the study</source>
        <translation>Studie wird geschrieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Loading the study</source>
        <translation>Studie wird geladen</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyTreeModel</name>
    <message>
        <location filename="../widgets/study/study_tree_model.cpp" line="+74"/>
        <source>right hand</source>
        <translation>rechte Hand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>left hand</source>
        <translation>linke Hand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>handover R→L</source>
        <translation>Übergabe R→L</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>handover L→R</source>
        <translation>Übergabe L→R</translation>
    </message>
    <message numerus="yes">
        <location line="+68"/>
        <source>%1 — %n block(s)</source>
        <translation>
            <numerusform>%1 — %n Block</numerusform>
            <numerusform>%1 — %n Blöcke</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Participant %1</source>
        <translation>Versuchsperson %1</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1 — %n trial(s)</source>
        <translation>
            <numerusform>%1 — %n Durchgang</numerusform>
            <numerusform>%1 — %n Durchgänge</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: block type %2</source>
        <translation>%1: Blocktyp %2</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Participant → block → trial (hover a trial for its full id)</source>
        <translation>Versuchsperson → Block → Durchgang (der Tooltip eines Durchgangs nennt seine volle Kennung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The object the trial&apos;s cue asks to pick up</source>
        <translation>Das Objekt, das laut Hinweis gegriffen werden soll</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the cue asks to put it down</source>
        <translation>Wo es laut Hinweis abgelegt werden soll</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length of the recording, in seconds</source>
        <translation>Länge der Aufzeichnung in Sekunden</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>%1: pick %2, place %3, cue %4</source>
        <translation>%1: greifen %2, ablegen %3, Hinweis %4</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Trial</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Place</source>
        <translation>Ablegen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelineLegend</name>
    <message>
        <location filename="../widgets/timeline/timeline_legend.cpp" line="+153"/>
        <source> (click to hide)</source>
        <translation> (Klicken zum Ausblenden)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> (hidden; click to show)</source>
        <translation> (ausgeblendet; Klicken zum Einblenden)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelinePanel</name>
    <message>
        <location filename="../widgets/timeline/timeline_panel.cpp" line="+54"/>
        <source>AOI per object</source>
        <translation>AOI je Objekt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>TPA per target</source>
        <translation>TPA je Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GS (grasp state)</source>
        <translation>GS (Greifzustand)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Score per candidate</source>
        <translation>Bewertung je Kandidat</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>P(AOI)</source>
        <translation>P(AOI)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TPA</source>
        <translation>TPA</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GS</source>
        <translation>GS</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>pickables</source>
        <translation>Greifobjekte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>placeables</source>
        <translation>Ablageorte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>hands</source>
        <translation>Hände</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>pick %1 %2</source>
        <comment>segment: target, L/R hand</comment>
        <translation>Greifen %1 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place %1 %2</source>
        <comment>segment: target, L/R hand</comment>
        <translation>Ablegen %1 %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>pick</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hand-over</source>
        <translation>Übergabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place</source>
        <translation>Ablegen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>score</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <location line="-59"/>
        <source>left hand</source>
        <translation>linke Hand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right hand</source>
        <translation>rechte Hand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TPA per target — %1</source>
        <translation>TPA je Ziel — %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GS (grasp state) — %1</source>
        <translation>GS (Greifzustand) — %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Score per candidate — %1</source>
        <translation>Bewertung je Kandidat — %1</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>no intention model loaded</source>
        <translation>kein Intentionsmodell geladen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1
The line marks the threshold, %2.</source>
        <translation>%1
Die Linie markiert die Schwelle, %2.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelinePlot</name>
    <message>
        <location filename="../widgets/timeline/timeline_plot.cpp" line="+101"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="+152"/>
        <location line="+28"/>
        <source>threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>A candidate is predicted when its score exceeds %1.</source>
        <translation>Ein Kandidat wird vorhergesagt, wenn seine Bewertung %1 übersteigt.</translation>
    </message>
    <message>
        <location line="+203"/>
        <source>≥ %1</source>
        <translation>≥ %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>≤ %1</source>
        <translation>≤ %1</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>Off the scale: curves above %1 are drawn at %1.</source>
        <translation>Außerhalb der Skala: Kurven über %1 werden bei %1 gezeichnet.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Off the scale: curves below %1 are drawn at %1.</source>
        <translation>Außerhalb der Skala: Kurven unter %1 werden bei %1 gezeichnet.</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TrialAnalysisCache</name>
    <message>
        <location filename="../widgets/replay/trial_analysis_cache.cpp" line="+54"/>
        <source>The intention model cannot score this trial: %1</source>
        <translation>Das Intentionsmodell kann diesen Durchgang nicht bewerten: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Features of %1 unavailable: %2</source>
        <translation>Merkmale von %1 nicht verfügbar: %2</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+66"/>
        <source>Try &apos;intentscope --help&apos; for more information.</source>
        <translation>„intentscope --help“ gibt weitere Informationen.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Exit status:
  0  success
  1  a bad command line, or with --screenshot any problem (printed on stderr)
</source>
        <translation>Exit-Status:
  0  Erfolg
  1  eine fehlerhafte Befehlszeile oder, mit --screenshot, jedes Problem (auf stderr ausgegeben)
</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Replay and analyse pick/place intention studies.</source>
        <translation>Greif- und Ablege-Intentionsstudien abspielen und analysieren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Display this help and exit.</source>
        <translation>Diese Hilfe anzeigen und beenden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Print the version and exit.</source>
        <translation>Die Version ausgeben und beenden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open the study in &lt;dir&gt;, or &apos;demo&apos; for the built-in simulated study.</source>
        <translation>Die Studie in &lt;dir&gt; öffnen (&apos;demo&apos;: die eingebaute simulierte Studie).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select trial &lt;id&gt;.</source>
        <translation>Durchgang &lt;id&gt; auswählen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seek to &lt;seconds&gt; of the trial.</source>
        <translation>Zu &lt;seconds&gt; des Durchgangs springen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score with the intention model &lt;file&gt; (from intentscope-cli train).</source>
        <translation>Mit dem Intentionsmodell &lt;file&gt; bewerten (aus intentscope-cli train).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the &lt;hand&gt; in the timelines: acting, left or right.</source>
        <translation>Die &lt;hand&gt; in den Zeitverläufen zeigen: acting, left oder right.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw the grippers with mesh &lt;file&gt;.</source>
        <translation>Die Greifer mit dem Mesh &lt;file&gt; zeichnen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start in the participant&apos;s-eye view.</source>
        <translation>In der Sicht der Versuchsperson starten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Render the window into &lt;png&gt; and exit.</source>
        <translation>Das Fenster in &lt;png&gt; rendern und beenden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Window size &lt;WxH&gt;, e.g. 1400x860 (with --screenshot 1600x1000 unless given).</source>
        <translation>Fenstergröße &lt;WxH&gt;, z. B. 1400x860 (mit --screenshot sonst 1600x1000).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The study folder to open, the same as --open DIR.</source>
        <translation>Der zu öffnende Studienordner, wie --open DIR.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>one study folder at most, got %1</source>
        <translation>höchstens ein Studienordner, erhalten: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>give the study as DIR or with --open, not both</source>
        <translation>die Studie entweder als DIR oder mit --open angeben, nicht beides</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>--size expects WxH (at least 320x240), got &quot;%1&quot;</source>
        <translation>--size erwartet BxH (mindestens 320x240), erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>--hand expects acting, left or right, got &quot;%1&quot;</source>
        <translation>--hand erwartet acting, left oder right, erhalten: „%1“</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>--time expects seconds, got &quot;%1&quot;</source>
        <translation>--time erwartet Sekunden, erhalten: „%1“</translation>
    </message>
</context>
</TS>
