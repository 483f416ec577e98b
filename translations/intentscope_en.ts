<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<!-- English plural forms only (Qt: the source text is English, but "%n trial(s)"
     needs a catalogue to become "1 trial" / "36 trials"). Every other English
     string is its source text. -->
<TS version="2.1" language="en_US">
<context>
    <name>intentscope::widgets::EvaluationRunner</name>
    <message numerus="yes">
        <source>%1: training %n fold(s)</source>
        <translation>
            <numerusform>%1: training %n fold</numerusform>
            <numerusform>%1: training %n folds</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyBrowser</name>
    <message numerus="yes">
        <source>Import summary (%n line(s))</source>
        <translation>
            <numerusform>Import summary (%n line)</numerusform>
            <numerusform>Import summary (%n lines)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyTreeModel</name>
    <message numerus="yes">
        <source>%1 — %n block(s)</source>
        <translation>
            <numerusform>%1 — %n block</numerusform>
            <numerusform>%1 — %n blocks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n trial(s)</source>
        <translation>
            <numerusform>%1 — %n trial</numerusform>
            <numerusform>%1 — %n trials</numerusform>
        </translation>
    </message>
</context>
</TS>
