<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
<context>
    <name>FeatureSeries</name>
    <message>
        <location filename="../widgets/replay/feature_series.cpp" line="+38"/>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>GS left</source>
        <translation>GS 左</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GS right</source>
        <translation>GS 右</translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <location filename="../widgets/export/figure_export.cpp" line="+29"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: ファイル名の拡張子は .png、.svg、.pdf のいずれかにしてください</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>%1: the figure is too small to draw</source>
        <translation>%1: 図が小さすぎて描画できません</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+43"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: 書き込めません: %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: width, height and dpi must be positive</source>
        <translation>%1: 幅、高さ、dpi は正の値にしてください</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: this figure exports as PNG only</source>
        <translation>%1: この図は PNG でのみエクスポートできます</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../widgets/mainwindow/language_menu.cpp" line="+17"/>
        <source>The language changes the next time Intentscope starts.</source>
        <translation>言語は次回 Intentscope を起動したときに切り替わります。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;System</source>
        <translation>システム(&amp;S)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Language</source>
        <translation>言語</translation>
    </message>
</context>
<context>
    <name>ModelFiles</name>
    <message>
        <location filename="../widgets/intent/model_files.cpp" line="+36"/>
        <source>Cannot load the intention model %1:
%2</source>
        <translation>意図モデル %1 を読み込めません:
%2</translation>
    </message>
</context>
<context>
    <name>ShortcutsDialog</name>
    <message>
        <location filename="../widgets/mainwindow/shortcuts_dialog.cpp" line="+52"/>
        <source>Keyboard Shortcuts</source>
        <translation>キーボードショートカット</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Menu</source>
        <translation>メニュー</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Command</source>
        <translation>コマンド</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortcut</source>
        <translation>ショートカット</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::AnalysisController</name>
    <message>
        <location filename="../widgets/mainwindow/analysis_controller.cpp" line="+51"/>
        <source>Analysis</source>
        <translation>分析</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Evaluation finished: results in the Analysis dock</source>
        <translation>評価が完了しました: 結果は「分析」ドックにあります</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot evaluate the study</source>
        <translation>スタディを評価できません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Evaluation cancelled</source>
        <translation>評価を中止しました</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Comparison finished: results in the Analysis dock&apos;s Compare tab</source>
        <translation>比較が完了しました: 結果は「分析」ドックの「比較」タブにあります</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+92"/>
        <location line="+57"/>
        <source>Cannot compare</source>
        <translation>比較できません</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Comparison cancelled</source>
        <translation>比較を中止しました</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+1"/>
        <source>the labels changed since</source>
        <translation>その後ラベルが変更されています</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Evaluate Study…</source>
        <translation>スタディを評価(&amp;E)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Co&amp;mpare…</source>
        <translation>比較(&amp;M)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Cancel Evaluation</source>
        <translation>評価を中止(&amp;C)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>E&amp;xport Report…</source>
        <translation>レポートをエクスポート(&amp;X)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the report into</source>
        <translation>レポートのエクスポート先</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot export the report</source>
        <translation>レポートをエクスポートできません</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot evaluate</source>
        <translation>評価できません</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+37"/>
        <source>Open a study first (File → Open Study…).</source>
        <translation>先にスタディを開いてください (ファイル → スタディを開く…)。</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>there is no such model</source>
        <translation>そのようなモデルはありません</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>current model %1</source>
        <translation>現在のモデル %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>previous model %1</source>
        <translation>以前のモデル %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>model %1</source>
        <translation>モデル %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>labels as edited</source>
        <translation>編集中のラベル</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>labels “%1”</source>
        <translation>ラベル「%1」</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, users CV, Δt %1 s, %2</source>
        <translation>、users 交差検証、Δt %1 s、%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Side %1: %2</source>
        <translation>%1 側: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Compare</source>
        <translation>比較</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comparing on %1…</source>
        <translation>%1 で比較中…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>side B of the comparison</source>
        <translation>比較の B 側</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>users fold %1 of side B of the comparison</source>
        <translation>比較の B 側の users フォールド %1</translation>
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
        <translation>キャンセル</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Evaluate Study</source>
        <translation>スタディの評価</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Evaluating %1…</source>
        <translation>%1 を評価中…</translation>
    </message>
    <message>
        <location line="+132"/>
        <source>There are no results to export: Analysis → Evaluate Study… first.</source>
        <translation>エクスポートする結果がありません: 先に 分析 → スタディを評価… を実行してください。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wrote %1 files to %2</source>
        <translation>%1 個のファイルを %2 に書き出しました</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>users fold %1 of the evaluation (tested %2)</source>
        <translation>評価の users フォールド %1 (テスト: %2)</translation>
    </message>
    <message>
        <location line="-207"/>
        <location line="+1"/>
        <source>the model changed since</source>
        <translation>その後モデルが変更されています</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::AnalysisPanel</name>
    <message>
        <location filename="../widgets/analysis/analysis_panel.cpp" line="+26"/>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Click a cell to list the samples behind it; double-click a sample to replay it.</source>
        <translation>セルをクリックすると該当するサンプルを一覧表示し、サンプルをダブルクリックすると再生します。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Trial / hand</source>
        <translation>試行 / 手</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time span [s]</source>
        <translation>時間範囲 [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>フレーム数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Best score</source>
        <translation>最高スコア</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Confusion matrix</source>
        <translation>混同行列</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Per class</source>
        <translation>クラス別</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Window size</source>
        <translation>ウィンドウ幅</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Earliness</source>
        <translation>早期性</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Ablation</source>
        <translation>アブレーション</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Hand-over</source>
        <translation>受け渡し</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Compare</source>
        <translation>比較</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>No evaluation yet: Analysis → Evaluate Study…</source>
        <translation>まだ評価していません: 分析 → スタディを評価…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2 participants, %3 trials, %4 segments; Δt %5 s, %6 rule; evaluated in %7 s</source>
        <translation>%1: 参加者 %2 名、試行 %3 件、セグメント %4 個; Δt %5 s、%6 規則; 評価時間 %7 s</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Analysis: %1</source>
        <translation>分析: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;b&gt;Stale:&lt;/b&gt; %1 — evaluate again for current results. %2</source>
        <translation>&lt;b&gt;古い結果:&lt;/b&gt; %1 — 最新の結果を得るには再評価してください。%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>true %1 → predicted %2: %3 samples, %4 % of the predicted samples of %1</source>
        <translation>正解 %1 → 予測 %2: サンプル %3 件、%1 の予測サンプルの %4 %</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>Features</source>
        <translation>特徴量</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Validation</source>
        <translation>検証</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F1 likelihood</source>
        <translation>F1 尤度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. likelihood</source>
        <translation>予測 尤度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F1 ratio</source>
        <translation>F1 比</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. ratio</source>
        <translation>予測 比</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pick↔place (ratio)</source>
        <translation>把持↔配置 (比)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>&lt;p&gt;&lt;b&gt;Hand-over detection&lt;/b&gt; (all features, users folds): %1 of %2 hand-over trials detected (%3 %) — a correct Hand Over from the giving to the receiving hand before the transfer.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;受け渡しの検出&lt;/b&gt; (全特徴量、users フォールド): 受け渡し試行 %2 件中 %1 件を検出 (%3 %) — 持ち替えの前に、渡す手から受け取る手への受け渡しを正しく予測したもの。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;p&gt;Lead before the transfer: median %1 s over the detected trials (range %2 – %3 s).&lt;/p&gt;</source>
        <translation>&lt;p&gt;持ち替えまでの先行時間: 検出された試行の中央値 %1 s (範囲 %2 – %3 s)。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::CompareDialog</name>
    <message>
        <location filename="../widgets/analysis/compare_dialog.cpp" line="+29"/>
        <location line="+37"/>
        <location line="+46"/>
        <source>Compare</source>
        <translation>比較</translation>
    </message>
    <message>
        <location line="-79"/>
        <source>A (before)</source>
        <translation>A (変更前)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>B (after)</source>
        <translation>B (変更後)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current model: %1</source>
        <translation>現在のモデル: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Previous model: %1</source>
        <translation>以前のモデル: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model file…</source>
        <translation>モデルファイル…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cross-validation of the labels as edited</source>
        <translation>編集中のラベルでの交差検証</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cross-validation of label version “%1”</source>
        <translation>ラベルのバージョン「%1」での交差検証</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Evaluate:</source>
        <translation>評価対象(&amp;E):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Window Δt:</source>
        <translation>ウィンドウ Δt(&amp;W):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scoring &amp;rule:</source>
        <translation>スコア規則(&amp;R):</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Compare with model</source>
        <translation>比較するモデル</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Intention models (*.json)</source>
        <translation>意図モデル (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model file: %1</source>
        <translation>モデルファイル: %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Choose the model file of side %1.</source>
        <translation>%1 側のモデルファイルを選んでください。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ComparePanel</name>
    <message>
        <location filename="../widgets/analysis/compare_panel.cpp" line="+33"/>
        <source>Analysis → Compare… evaluates two models, label versions or settings on this study.</source>
        <translation>分析 → 比較… で、2 つのモデル、ラベルのバージョン、または設定をこのスタディで評価します。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Per class</source>
        <translation>クラス別</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Confusion matrices</source>
        <translation>混同行列</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Trial / hand</source>
        <translation>試行 / 手</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time span [s]</source>
        <translation>時間範囲 [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>フレーム数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>True</source>
        <translation>正解</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>A predicted</source>
        <translation>A の予測</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>B predicted</source>
        <translation>B の予測</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Changed samples</source>
        <translation>変化したサンプル</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&lt;b&gt;A&lt;/b&gt;: %1 — macro F1 %2 %, predictability %3 %&lt;br&gt;&lt;b&gt;B&lt;/b&gt;: %4 — macro F1 %5 %, predictability %6 %&lt;br&gt;%7 samples in both; %8 changed their prediction: %9 now right (fixed), %10 now wrong (broken).</source>
        <translation>&lt;b&gt;A&lt;/b&gt;: %1 — マクロ F1 %2 %、予測可能性 %3 %&lt;br&gt;&lt;b&gt;B&lt;/b&gt;: %4 — マクロ F1 %5 %、予測可能性 %6 %&lt;br&gt;両方にあるサンプル %7 件のうち %8 件で予測が変化: %9 件が正解に (改善)、%10 件が不正解に (悪化)。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Class</source>
        <translation>クラス</translation>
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
        <translation>予測 A [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pred. B [%]</source>
        <translation>予測 B [%]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ΔPred.</source>
        <translation>Δ予測</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="-57"/>
        <source>&lt;b&gt;Stale:&lt;/b&gt; %1 — compare again for current results.&lt;br&gt;%2</source>
        <translation>&lt;b&gt;古い結果:&lt;/b&gt; %1 — 最新の結果を得るには再度比較してください。&lt;br&gt;%2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::CompareRunner</name>
    <message>
        <location filename="../widgets/analysis/compare_runner.cpp" line="+34"/>
        <source>%1: features</source>
        <translation>%1: 特徴量</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: testing the model</source>
        <translation>%1: モデルをテスト中</translation>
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
        <translation>スタディの評価</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Always evaluated: the confusion matrix, per-class scores, window sweep, earliness and hand-over come from all features with users folds</source>
        <translation>常に評価される項目: 混同行列、クラス別スコア、ウィンドウ幅の掃引、早期性、受け渡しは、全特徴量と users フォールドで求めます</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Feature sets:</source>
        <translation>特徴量セット:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>users and hands</source>
        <translation>users と hands</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>users (%1 folds across participants)</source>
        <translation>users (参加者にわたる %1 フォールド)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hands (train on one, test on the other)</source>
        <translation>hands (片手で学習し、もう一方の手でテスト)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation:</source>
        <translation>検証:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Window Δt:</source>
        <translation>ウィンドウ Δt:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Log-likelihood threshold:</source>
        <translation>対数尤度のしきい値:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The rule the results lead with; the ablation shows both</source>
        <translation>結果の主に用いる規則 (アブレーションでは両方を表示)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scoring rule:</source>
        <translation>スコア規則:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>AOI geometry:</source>
        <translation>AOI の形状:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window-size sweep (0.15–1.2 s)</source>
        <translation>ウィンドウ幅の掃引 (0.15–1.2 s)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Evaluate</source>
        <translation>評価</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Runs what intentscope-cli evaluate runs, on the labels as edited.</source>
        <translation>intentscope-cli evaluate と同じ処理を、編集中のラベルで実行します。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::EvaluationRunner</name>
    <message>
        <location filename="../widgets/analysis/evaluation_runner.cpp" line="+20"/>
        <source>computing features: %1 of %2 trials</source>
        <translation>特徴量を計算中: 試行 %2 件中 %1 件</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%1: training %n fold(s)</source>
        <translation>
            <numerusform>%1: %n 個のフォールドを学習中</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: testing</source>
        <translation>%1: テスト中</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: fold %2 of %3 tested (%4)</source>
        <translation>%1: フォールド %2 / %3 をテスト済み (%4)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>window %1 s tested</source>
        <translation>窓 %1 秒をテスト済み</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fixation baseline compared</source>
        <translation>注視ベースラインと比較済み</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>hand-over detection done</source>
        <translation>受け渡し検出が完了</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureController</name>
    <message>
        <location filename="../widgets/mainwindow/figure_controller.cpp" line="+25"/>
        <source>Export Figure…</source>
        <translation>図をエクスポート…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Export &amp;Figure…</source>
        <translation>図をエクスポート(&amp;F)…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Timelines (as shown)</source>
        <translation>タイムライン (表示どおり)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D view (current frame)</source>
        <translation>3D ビュー (現在のフレーム)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the 3D view cannot render %2 pixels wide</source>
        <translation>%1: 3D ビューは幅 %2 ピクセルで描画できません</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: 書き込めません: %2</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureExportDialog</name>
    <message>
        <location filename="../widgets/export/figure_export_dialog.cpp" line="+34"/>
        <location line="+158"/>
        <location line="+27"/>
        <source>Export Figure</source>
        <translation>図のエクスポート</translation>
    </message>
    <message>
        <location line="-178"/>
        <source>Browse…</source>
        <translation>参照…</translation>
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
        <translation>図に合わせる</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One column</source>
        <translation>1 段幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Two columns</source>
        <translation>2 段幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IEEE one column: 88.9 mm (3.5 in)</source>
        <translation>IEEE 1 段幅: 88.9 mm (3.5 in)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IEEE two columns: 181.9 mm (7.16 in)</source>
        <translation>IEEE 2 段幅: 181.9 mm (7.16 in)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Also write the data it draws as CSV (same name, .csv)</source>
        <translation>描画データも CSV で書き出す (同じ名前、.csv)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Figure:</source>
        <translation>図(&amp;F):</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;File:</source>
        <translation>ファイル(&amp;F):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F&amp;ormat:</source>
        <translation>形式(&amp;O):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Width:</source>
        <translation>幅(&amp;W):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Height:</source>
        <translation>高さ(&amp;H):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Resolution:</source>
        <translation>解像度(&amp;R):</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export</source>
        <translation>エクスポート</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>PNG image</source>
        <translation>PNG 画像</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SVG (vector)</source>
        <translation>SVG (ベクター)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF (vector, for LaTeX)</source>
        <translation>PDF (ベクター、LaTeX 用)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1 × %2 pixels</source>
        <translation>%1 × %2 ピクセル</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 pixels wide</source>
        <translation>幅 %1 ピクセル</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vector graphics, text kept as text</source>
        <translation>ベクター画像 (文字はテキストのまま)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>PNG image (*.png)</source>
        <translation>PNG 画像 (*.png)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SVG image (*.svg)</source>
        <translation>SVG 画像 (*.svg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF document (*.pdf)</source>
        <translation>PDF 文書 (*.pdf)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No figure to export.</source>
        <translation>エクスポートする図がありません。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a file to export to.</source>
        <translation>エクスポート先のファイルを選んでください。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::FigureView</name>
    <message>
        <location filename="../widgets/analysis/figure_view.cpp" line="+22"/>
        <source>Export Figure…</source>
        <translation>図をエクスポート…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>There is no figure to export.</source>
        <translation>エクスポートする図がありません。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::HandSelector</name>
    <message>
        <location filename="../widgets/replay/hand_selector.cpp" line="+17"/>
        <source>Acting</source>
        <translation>動作中</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The hand whose TPA, GS, log-likelihoods and predicted paths are shown. Acting: the hand of the labeled segment under the time cursor, else the block&apos;s picking hand.</source>
        <translation>TPA、GS、対数尤度、予測経路を表示する手。動作中: 時刻カーソル位置のラベル付きセグメントの手、なければブロックで把持する手。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Hand:</source>
        <translation>手(&amp;H):</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Acting (left)</source>
        <translation>動作中 (左)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Acting (right)</source>
        <translation>動作中 (右)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ImportDialog</name>
    <message>
        <location filename="../widgets/study/import_dialog.cpp" line="+55"/>
        <source>Import Recording</source>
        <translation>記録のインポート</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HOT3D / Project Aria recording (folder)</source>
        <translation>HOT3D / Project Aria の記録 (フォルダー)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV logs through a mapping file (JSON)</source>
        <translation>対応付けファイル (JSON) による CSV ログ</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HOT3D options</source>
        <translation>HOT3D のオプション</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>DVT-S (default)</source>
        <translation>DVT-S (既定)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DVT-L</source>
        <translation>DVT-L</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Replace an existing study there</source>
        <translation>既存のスタディを置き換える</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Personalized when present, else general</source>
        <translation>個人向けがあればそれ、なければ汎用</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Personalized</source>
        <translation>個人向け</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>General</source>
        <translation>汎用</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Derive from the closed-loop trajectory</source>
        <translation>クローズドループ軌跡から求める</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>device time − time code, ns</source>
        <translation>デバイス時刻 − タイムコード、ns</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Aligned: z up, the wearer facing +y</source>
        <translation>整列: z が上、装着者は +y を向く</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>HOT3D&apos;s world unchanged</source>
        <translation>HOT3D のワールド座標のまま</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>NAME=SX,SY,SZ (m), one object per line, e.g. coffee_pot=0.16,0.16,0.22</source>
        <translation>NAME=SX,SY,SZ (m)、1 行に 1 オブジェクト。例: coffee_pot=0.16,0.16,0.22</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boxes of objects that have no mesh in the object library, in the object&apos;s frame, centred at its origin. Without one such an object is left out of the scene (the import summary says which).</source>
        <translation>オブジェクトライブラリにメッシュのないオブジェクトの直方体。オブジェクト座標系で原点を中心とする。指定がなければそのオブジェクトはシーンから除かれる(インポートの概要に示される)。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>SX,SY,SZ (m) for every other object without a mesh; empty: none</source>
        <translation>SX,SY,SZ (m)、メッシュのない他のすべてのオブジェクト用。空欄: なし</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>names, separated by commas; empty: every object that moves</source>
        <translation>名前をカンマ区切りで。空欄: 動くすべてのオブジェクト</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NAME=CX,CY,CZ,SX,SY,SZ (m, HOT3D world), one region per line</source>
        <translation>NAME=CX,CY,CZ,SX,SY,SZ (m、HOT3D ワールド)、1 行に 1 領域</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Axis-aligned boxes in HOT3D&apos;s world coordinates where objects are put down: the placeables. Without a region place intentions are not estimated.</source>
        <translation>物体が置かれる HOT3D ワールド座標の軸平行な直方体: 配置先。領域がなければ配置の意図は推定されない。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Aria device:</source>
        <translation>Aria デバイス:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eye gaze:</source>
        <translation>視線:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clock offset:</source>
        <translation>時計のオフセット:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World frame:</source>
        <translation>ワールド座標系:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Object boxes:</source>
        <translation>オブジェクトの直方体:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Default object box:</source>
        <translation>既定の直方体:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pickable objects:</source>
        <translation>把持対象:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place regions:</source>
        <translation>配置領域:</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Format:</source>
        <translation>形式:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Source:</source>
        <translation>入力元:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Study folder to write:</source>
        <translation>書き出すスタディのフォルダー:</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Clock offset</source>
        <translation>時計のオフセット</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Object boxes, line %1</source>
        <translation>オブジェクトの直方体、%1 行目</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Default object box</source>
        <translation>既定の直方体</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Place regions, line %1</source>
        <translation>配置領域、%1 行目</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Choose the recording folder or the mapping file to import.</source>
        <translation>インポートする記録フォルダまたはマッピングファイルを選んでください。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose the study folder to write.</source>
        <translation>書き出すスタディフォルダを選んでください。</translation>
    </message>
    <message>
        <location line="-111"/>
        <source>Import</source>
        <translation>インポート</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>HOT3D recording folder</source>
        <translation>HOT3D の記録フォルダー</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mapping file</source>
        <translation>対応付けファイル</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mapping (*.json)</source>
        <translation>対応付け (*.json)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Study folder to write</source>
        <translation>書き出すスタディのフォルダー</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelController</name>
    <message>
        <location filename="../widgets/mainwindow/label_controller.cpp" line="+38"/>
        <location line="+145"/>
        <source>Cannot save labels</source>
        <translation>ラベルを保存できません</translation>
    </message>
    <message>
        <location line="-140"/>
        <source>&amp;Save Labels</source>
        <translation>ラベルを保存(&amp;S)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Labels &amp;As…</source>
        <translation>名前を付けてラベルを保存(&amp;A)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Labels As &amp;Version…</source>
        <translation>ラベルをバージョンとして保存(&amp;V)…</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Cannot open label version</source>
        <translation>ラベルのバージョンを開けません</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Editing the labels of %1</source>
        <translation>%1 のラベルを編集中</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+19"/>
        <source>Cannot restore autosaved labels</source>
        <translation>自動保存されたラベルを復元できません</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>Restore autosaved labels?</source>
        <translation>自動保存されたラベルを復元しますか?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Labels of this study were autosaved at %1 but never saved — Intentscope may have stopped unexpectedly. Restore them (you can still undo), or discard them?</source>
        <translation>このスタディのラベルは %1 に自動保存されましたが、保存されていません — Intentscope が予期せず終了した可能性があります。復元しますか (元に戻すこともできます)、それとも破棄しますか?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Restore</source>
        <translation>復元</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Discard</source>
        <translation>破棄</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Restored the autosaved labels (%1)</source>
        <translation>自動保存されたラベルを復元しました (%1)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Unsaved labels</source>
        <translation>未保存のラベル</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The labels have unsaved changes. Save them first?</source>
        <translation>ラベルに未保存の変更があります。先に保存しますか?</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The study&apos;s folder is read-only: choose where to save the labels</source>
        <translation>スタディのフォルダーは読み取り専用です: ラベルの保存先を選んでください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is in a read-only folder; use File → Save Labels As…</source>
        <translation>%1 は読み取り専用のフォルダーにあります。ファイル → 名前を付けてラベルを保存… を使ってください</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+7"/>
        <source>Labels saved to %1</source>
        <translation>ラベルを %1 に保存しました</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save labels as</source>
        <translation>名前を付けてラベルを保存</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Labels CSV (*.csv)</source>
        <translation>ラベル CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+8"/>
        <source>Cannot save label version</source>
        <translation>ラベルのバージョンを保存できません</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>&quot;%1&quot; cannot name a version: %2</source>
        <translation>「%1」はバージョン名に使えません: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Labels saved as version %1 (%2)</source>
        <translation>ラベルをバージョン %1 として保存しました (%2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save labels as version</source>
        <translation>ラベルをバージョンとして保存</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version name (letters, digits, - _ .):</source>
        <translation>バージョン名 (英字、数字、- _ .):</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelDocument</name>
    <message>
        <location filename="../widgets/labeling/label_document.cpp" line="+34"/>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pick</source>
        <translation>把持</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place</source>
        <translation>配置</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>trial exists</source>
        <translation>試行が存在する</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>start before end</source>
        <translation>開始が終了より前</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>inside trial</source>
        <translation>試行の範囲内</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>target exists</source>
        <translation>ターゲットが存在する</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>target fits phase</source>
        <translation>ターゲットがフェーズに合う</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no overlap</source>
        <translation>重なりなし</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>no trial &quot;%1&quot; in the study</source>
        <translation>スタディに試行「%1」がありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>end %1 s is not after start %2 s</source>
        <translation>終了 %1 s が開始 %2 s より後ではありません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>start %1 s is before the trial&apos;s first frame at %2 s</source>
        <translation>開始 %1 s が試行の最初のフレーム (%2 s) より前です</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>end %1 s is after the trial&apos;s last frame at %2 s</source>
        <translation>終了 %1 s が試行の最後のフレーム (%2 s) より後です</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no object &quot;%1&quot; in the scene</source>
        <translation>シーンにオブジェクト「%1」がありません</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 cannot be picked by the %2 hand: a pickable object is needed</source>
        <translation>%1 は%2手で把持できません: 把持可能なオブジェクトが必要です</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is no place for the %2 hand: a placeable object or the other hand&apos;s gripper is needed</source>
        <translation>%1 は%2手の配置先になりません: 配置可能なオブジェクトか、もう一方の手のグリッパーが必要です</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>overlaps the %1 of %2 [%3 s, %4 s]</source>
        <translation>%2 の%1 [%3 s, %4 s] と重なっています</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 %2 %3: %4 — %5</source>
        <translation>%1 %2 %3: %4 — %5</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>no study is open</source>
        <translation>スタディが開かれていません</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::LabelStore</name>
    <message>
        <location filename="../widgets/labeling/label_store.cpp" line="+92"/>
        <source>No study is open, so there are no labels to save.</source>
        <translation>スタディが開かれていないため、保存するラベルがありません。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No file was given to save the labels to.</source>
        <translation>ラベルの保存先ファイルが指定されていません。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot save the labels to %1: %2</source>
        <translation>ラベルを %1 に保存できません: %2</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Cannot autosave the labels to %1: %2</source>
        <translation>ラベルを %1 に自動保存できません: %2</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>The autosaved labels %1 cannot be checked: no study is open.</source>
        <translation>自動保存されたラベル %1 を検査できません: スタディが開かれていません。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The autosaved labels %1 cannot be restored: %2</source>
        <translation>自動保存されたラベル %1 を復元できません: %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>There are no autosaved labels to restore.</source>
        <translation>復元する自動保存ラベルはありません。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore Autosaved Labels</source>
        <translation>自動保存されたラベルを復元</translation>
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
        <translation>スタディ</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Timelines</source>
        <translation>タイムライン</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;labels as opened&gt;</source>
        <translation>&lt;開いたときのラベル&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit History</source>
        <translation>編集履歴</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>3D view unavailable</source>
        <translation>3D ビューを使用できません</translation>
    </message>
    <message>
        <location line="+65"/>
        <location line="+220"/>
        <location line="+34"/>
        <source>Cannot open study</source>
        <translation>スタディを開けません</translation>
    </message>
    <message>
        <location line="-246"/>
        <source>Open a study with File → Open Study…</source>
        <translation>ファイル → スタディを開く… でスタディを開いてください</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open Study…</source>
        <translation>スタディを開く(&amp;O)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;Demo Study</source>
        <translation>デモスタディを開く(&amp;D)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Import Recording…</source>
        <translation>記録をインポート(&amp;I)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>最近使ったスタディ(&amp;R)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Load &amp;Gripper Mesh…</source>
        <translation>グリッパーのメッシュを読み込む(&amp;G)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use &amp;Built-in Gripper Mesh</source>
        <translation>組み込みのグリッパーメッシュを使う(&amp;B)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save &amp;Screenshot…</source>
        <translation>スクリーンショットを保存(&amp;S)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save screenshot</source>
        <translation>スクリーンショットの保存</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG 画像 (*.png)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Participant&apos;s-Eye View</source>
        <translation>参加者の視点(&amp;P)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Frame All</source>
        <translation>全体を表示(&amp;F)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Reset Camera</source>
        <translation>カメラをリセット(&amp;R)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Model</source>
        <translation>モデル(&amp;M)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Analysis</source>
        <translation>分析(&amp;A)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Playback</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>キーボードショートカット(&amp;K)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;About Intentscope</source>
        <translation>Intentscope について(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Intentscope</source>
        <translation>Intentscope について</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intentscope %1
Intention estimation from gaze and hand motion.</source>
        <translation>Intentscope %1
視線と手の動きからの意図推定。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>やり直す(&amp;R)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Labels</source>
        <translation>ラベル(&amp;L)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Play / Pause</source>
        <translation>再生 / 一時停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Next Frame</source>
        <translation>次のフレーム</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous Frame</source>
        <translation>前のフレーム</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forward 100 ms</source>
        <translation>100 ms 進む</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back 100 ms</source>
        <translation>100 ms 戻る</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trial Start</source>
        <translation>試行の先頭</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trial End</source>
        <translation>試行の末尾</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Faster</source>
        <translation>速く</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slower</source>
        <translation>遅く</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real Time (1×)</source>
        <translation>実時間 (1×)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 (not found)</source>
        <translation>%1 (見つかりません)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(none)</source>
        <translation>(なし)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear Recent</source>
        <translation>履歴を消去(&amp;C)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open study directory</source>
        <translation>スタディのディレクトリを開く</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Load gripper mesh</source>
        <translation>グリッパーのメッシュを読み込む</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Meshes (*.obj *.stl *.STL *.dae *.gltf *.glb);;All files (*)</source>
        <translation>メッシュ (*.obj *.stl *.STL *.dae *.gltf *.glb);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the import of %1</source>
        <translation>%1 のインポート</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+9"/>
        <source>the demo study</source>
        <translation>デモスタディ</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+10"/>
        <source>Loading %1…</source>
        <translation>%1 を読み込み中…</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1[*] — Intentscope</source>
        <translation>%1[*] — Intentscope</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Opened %1 (%2 trials)</source>
        <translation>%1 を開きました (試行 %2 件)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1; scored with the intention model %2</source>
        <translation>%1。意図モデル %2 でスコアを計算します</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Unknown trial</source>
        <translation>不明な試行</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The open study has no trial &quot;%1&quot;.</source>
        <translation>開いているスタディに試行「%1」はありません。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Gripper mesh: %1</source>
        <translation>グリッパーのメッシュ: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot load gripper mesh</source>
        <translation>グリッパーのメッシュを読み込めません</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Cannot save screenshot</source>
        <translation>スクリーンショットを保存できません</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cannot write the image %1</source>
        <translation>画像 %1 を書き込めません</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>computing features of %1…</source>
        <translation>%1 の特徴量を計算中…</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ModelController</name>
    <message>
        <location filename="../widgets/mainwindow/model_controller.cpp" line="+43"/>
        <source>Intention model trained and saved as %1</source>
        <translation>意図モデルを学習し、%1 として保存しました</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>training failed — see the error message</source>
        <translation>学習に失敗しました — エラーメッセージを参照してください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training failed</source>
        <translation>学習に失敗しました</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Load Model…</source>
        <translation>モデルを読み込む(&amp;L)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Load intention model</source>
        <translation>意図モデルの読み込み</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intention models (*.json);;All files (*)</source>
        <translation>意図モデル (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Train on This Study</source>
        <translation>このスタディで学習(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Cancel Training</source>
        <translation>学習を中止(&amp;C)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model &amp;Info…</source>
        <translation>モデル情報(&amp;I)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save Model As…</source>
        <translation>名前を付けてモデルを保存(&amp;S)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save intention model</source>
        <translation>意図モデルの保存</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intention model (*.json)</source>
        <translation>意図モデル (*.json)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Unload Model</source>
        <translation>モデルを解除(&amp;U)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Intention model: %1</source>
        <translation>意図モデル: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot load intention model</source>
        <translation>意図モデルを読み込めません</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Scores of %1</source>
        <translation>%1 のスコア</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot train a model</source>
        <translation>モデルを学習できません</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a study first (File → Open Study…).</source>
        <translation>先にスタディを開いてください (ファイル → スタディを開く…)。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>No model of the demo study yet: Model → Train on This Study trains one.</source>
        <translation>デモスタディのモデルはまだありません: モデル → このスタディで学習 で作成できます。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the demo study</source>
        <translation>デモスタディ</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Training</source>
        <translation>学習</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Training on %1…</source>
        <translation>%1 で学習中…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>training a model of %1…</source>
        <translation>%1 のモデルを学習中…</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+3"/>
        <source>Training on %1: %2</source>
        <translation>%1 で学習中: %2</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>training a model of %1 — %2</source>
        <translation>%1 のモデルを学習中 — %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>training cancelled — Model → Train on This Study starts it again</source>
        <translation>学習を中止しました — モデル → このスタディで学習 で再開できます</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training cancelled</source>
        <translation>学習を中止しました</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+6"/>
        <source>Cannot save the model</source>
        <translation>モデルを保存できません</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>No intention model is loaded.</source>
        <translation>意図モデルが読み込まれていません。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Intention model saved to %1</source>
        <translation>意図モデルを %1 に保存しました</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>No intention model. Load one (Model → Load Model…) or train one on the open study (Model → Train on This Study).</source>
        <translation>意図モデルがありません。読み込むか (モデル → モデルを読み込む…)、開いているスタディで学習してください (モデル → このスタディで学習)。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Model: %1</source>
        <translation>モデル: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File: %1</source>
        <translation>ファイル: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: trained here (Model → Train on This Study)</source>
        <translation>由来: ここで学習 (モデル → このスタディで学習)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: loaded from this file</source>
        <translation>由来: このファイルから読み込み</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: the demo study&apos;s model, trained once and kept in this file</source>
        <translation>由来: デモスタディのモデル (一度学習してこのファイルに保存)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: a fold of the evaluation in the Analysis dock (not saved)</source>
        <translation>由来: 「分析」ドックの評価のフォールド (未保存)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Study: %1</source>
        <translation>スタディ: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Participants: %1</source>
        <translation>参加者: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hands: %1</source>
        <translation>手: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trained: %1</source>
        <translation>学習日時: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Labels: not recorded</source>
        <translation>ラベル: 記録なし</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Labels: the default labels (derived from the trigger)</source>
        <translation>ラベル: 既定のラベル (トリガーから導出)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Labels: %1 (%2), SHA-256 %3%4</source>
        <translation>ラベル: %1 (%2)、SHA-256 %3%4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, with unsaved edits</source>
        <translation>、未保存の編集あり</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Features: %1 · window %2 s · scoring %3 · AOI shapes %4</source>
        <translation>特徴量: %1 · ウィンドウ %2 s · スコア規則 %3 · AOI 形状 %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>converged</source>
        <translation>収束</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not converged</source>
        <translation>未収束</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick model: sequences %1, EM iterations %2, %3</source>
        <translation>把持モデル: 系列 %1、EM 反復 %2、%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place model: sequences %1, EM iterations %2, %3</source>
        <translation>配置モデル: 系列 %1、EM 反復 %2、%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Engine version: %1</source>
        <translation>エンジンのバージョン: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Intention model</source>
        <translation>意図モデル</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::ModelTrainer</name>
    <message>
        <location filename="../widgets/intent/model_trainer.cpp" line="+24"/>
        <source>computing features: %1 of %2 trials</source>
        <translation>特徴量を計算中: 試行 %2 件中 %1 件</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>fitting the pick and place models…</source>
        <translation>把持モデルと配置モデルを推定中…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Cannot train a model on %1:
%2</source>
        <translation>%1 でモデルを学習できません:
%2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::PlaybackBar</name>
    <message>
        <location filename="../widgets/playback/playback_bar.cpp" line="+54"/>
        <source>Play / pause (Space)</source>
        <translation>再生 / 一時停止 (Space)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Replay speed</source>
        <translation>再生速度</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Speed</source>
        <translation>速度</translation>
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
        <translation>試行が選択されていません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>scoring %1…</source>
        <translation>%1 をスコア計算中…</translation>
    </message>
    <message>
        <location line="-20"/>
        <location line="+22"/>
        <source>computing features of %1…</source>
        <translation>%1 の特徴量を計算中…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no intention model: Model → Load Model… or Train on This Study</source>
        <translation>意図モデルがありません: モデル → モデルを読み込む… または このスタディで学習</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SceneView</name>
    <message>
        <location filename="../widgets/sceneview/scene_view.cpp" line="+138"/>
        <location line="+43"/>
        <location line="+131"/>
        <source>OpenGL: cannot create a context for the 3D view</source>
        <translation>OpenGL: 3D ビューのコンテキストを作成できません</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>OpenGL 3.3 core is not available (got %1.%2)</source>
        <translation>OpenGL 3.3 core を使用できません (利用可能: %1.%2)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>OpenGL: cannot create the gaze footprint buffer (GL_R32F)</source>
        <translation>OpenGL: 視線フットプリントのバッファー (GL_R32F) を作成できません</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>OpenGL: shader %1 failed to build: %2</source>
        <translation>OpenGL: シェーダー %1 をビルドできません: %2</translation>
    </message>
    <message>
        <location line="+307"/>
        <source>%1   t = %2 s   frame %3%4%5</source>
        <translation>%1   t = %2 s   フレーム %3%4%5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>   gaze invalid</source>
        <translation>   視線無効</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>   (participant&apos;s eye)</source>
        <translation>   (参加者の視点)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>AOI %1 %2</source>
        <translation>AOI %1 %2</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SegmentModel</name>
    <message>
        <location filename="../widgets/timeline/segment_model.cpp" line="+42"/>
        <source>pick %1 (left hand)</source>
        <translation>把持 %1 (左手)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pick %1 (right hand)</source>
        <translation>把持 %1 (右手)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place %1 (left hand)</source>
        <translation>配置 %1 (左手)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place %1 (right hand)</source>
        <translation>配置 %1 (右手)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::SegmentTrack</name>
    <message>
        <location filename="../widgets/labeling/segment_actions.cpp" line="+28"/>
        <source>Next Segment</source>
        <translation>次のセグメント</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous Segment</source>
        <translation>前のセグメント</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark Start of New Segment</source>
        <translation>新しいセグメントの開始をマーク</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mark End and Create Segment</source>
        <translation>終了をマークしてセグメントを作成</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move Start to Cursor</source>
        <translation>開始をカーソル位置へ移動</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move End to Cursor</source>
        <translation>終了をカーソル位置へ移動</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment to Cursor</source>
        <translation>セグメントをカーソル位置へ移動</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment One Frame Earlier</source>
        <translation>セグメントを 1 フレーム前へ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment One Frame Later</source>
        <translation>セグメントを 1 フレーム後へ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment 10 Frames Earlier</source>
        <translation>セグメントを 10 フレーム前へ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move Segment 10 Frames Later</source>
        <translation>セグメントを 10 フレーム後へ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change Target…</source>
        <translation>ターゲットを変更…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switch Pick / Place</source>
        <translation>把持 / 配置を切り替え</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move to Other Hand</source>
        <translation>もう一方の手へ移動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Split at Cursor</source>
        <translation>カーソル位置で分割</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Merge with Neighbour</source>
        <translation>隣と結合</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete Segment</source>
        <translation>セグメントを削除</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancel Drag or Mark</source>
        <translation>ドラッグまたはマークを取り消し</translation>
    </message>
    <message>
        <location filename="../widgets/labeling/segment_track.cpp" line="+33"/>
        <source>frame</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trigger press</source>
        <translation>トリガー押下</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trigger release</source>
        <translation>トリガー解放</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gaze on target</source>
        <translation>ターゲット注視</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pick</source>
        <translation>把持</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>place</source>
        <translation>配置</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Labeled segments: drag a boundary or a segment, drag on an empty stretch to create one (hold Shift to snap to frames only); right click for the edits</source>
        <translation>ラベル付きセグメント: 境界やセグメントをドラッグ、空いた区間をドラッグして新規作成 (Shift を押しながらでフレームにのみ吸着); 右クリックで編集メニュー</translation>
    </message>
    <message>
        <location line="+148"/>
        <source>%1: not possible here</source>
        <translation>%1: ここではできません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 refused: %2</source>
        <translation>「%1」は拒否されました: %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Select a segment first (click it, or Tab)</source>
        <translation>先にセグメントを選択してください (クリック、または Tab)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Delete segment</source>
        <translation>セグメントの削除</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Split refused: the cursor (%1 s) is not inside the selected segment</source>
        <translation>分割は拒否されました: カーソル (%1 s) が選択したセグメント内にありません</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Split segment</source>
        <translation>セグメントの分割</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merge refused: the selected segment&apos;s hand has no other segment</source>
        <translation>結合は拒否されました: 選択したセグメントの手には他のセグメントがありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merge segments</source>
        <translation>セグメントの結合</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change phase</source>
        <translation>フェーズの変更</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Move segment to the other hand</source>
        <translation>セグメントをもう一方の手へ移動</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change target</source>
        <translation>ターゲットの変更</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Target of the %1</source>
        <translation>%1のターゲット</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Mark the start with I first</source>
        <translation>先に I で開始をマークしてください</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+178"/>
        <source>Create segment</source>
        <translation>セグメントの作成</translation>
    </message>
    <message>
        <location line="-171"/>
        <location line="+7"/>
        <location line="+169"/>
        <source>Move boundary</source>
        <translation>境界の移動</translation>
    </message>
    <message>
        <location line="-160"/>
        <location line="+19"/>
        <location line="+141"/>
        <source>Move segment</source>
        <translation>セグメントの移動</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>in</source>
        <translation>開始</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyBrowser</name>
    <message>
        <location filename="../widgets/study/study_browser.cpp" line="+45"/>
        <source>The label set being edited: the study&apos;s labels.csv or a version saved with File → Save Labels As Version… (labels/&lt;name&gt;.csv). Training records it.</source>
        <translation>編集中のラベルセット: スタディの labels.csv、または ファイル → ラベルをバージョンとして保存… で保存したバージョン (labels/&lt;name&gt;.csv)。学習時に記録されます。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Labels:</source>
        <translation>ラベル(&amp;L):</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>&lt;i&gt;This study&apos;s import record cannot be read:&lt;/i&gt; %1</source>
        <translation>&lt;i&gt;このスタディのインポート記録を読めません:&lt;/i&gt; %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a HOT3D / Project Aria recording</source>
        <translation>HOT3D / Project Aria の記録</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV logs through a mapping file</source>
        <translation>マッピングファイル経由の CSV ログ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Imported from %1.</source>
        <translation>%1 からインポート。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;Its labels are derived&lt;/b&gt; from the data by a rule, not recorded; the label version “derived” keeps them.</source>
        <translation>&lt;b&gt;ラベルは導出されたもの&lt;/b&gt;で、記録ではなくデータから規則で求めた。ラベル版「derived」に保存されている。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>labels.csv has been changed since the import.</source>
        <translation>labels.csv はインポート後に変更された。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Its labels are the recording&apos;s own.</source>
        <translation>ラベルは記録そのもののもの。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Source: %1
Imported: %2 (engine %3)</source>
        <translation>ソース: %1
インポート: %2 (エンジン %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rule: %1</source>
        <translation>規則: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Import summary (%n line(s))</source>
        <translation>
            <numerusform>インポートの概要 (%n 行)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No study open (File → Open Study…)</source>
        <translation>スタディが開かれていません (ファイル → スタディを開く…)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 participants, %3 trials, %4 Hz</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: 参加者 %2 名、試行 %3 件、%4 Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;br&gt;&lt;i&gt;No placeable object in the scene: place intentions are not estimated.&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;i&gt;シーンに配置可能なオブジェクトがありません: 配置の意図は推定されません。&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyLoader</name>
    <message>
        <location filename="../widgets/study/study_loader.cpp" line="+18"/>
        <source>Cannot open the study %1:
%2</source>
        <translation>スタディ %1 を開けません:
%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reading the recording</source>
        <translation>記録を読み込み中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aligning the streams onto frames</source>
        <translation>ストリームをフレームに整列中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deriving grasps and segments</source>
        <translation>把持とセグメントを導出中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writing the study</source>
        <translation>スタディを書き込み中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Loading the study</source>
        <translation>スタディを読み込み中</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::StudyTreeModel</name>
    <message>
        <location filename="../widgets/study/study_tree_model.cpp" line="+74"/>
        <source>right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>handover R→L</source>
        <translation>受け渡し 右→左</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>handover L→R</source>
        <translation>受け渡し 左→右</translation>
    </message>
    <message numerus="yes">
        <location line="+68"/>
        <source>%1 — %n block(s)</source>
        <translation>
            <numerusform>%1 — %n ブロック</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Participant %1</source>
        <translation>参加者 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1 — %n trial(s)</source>
        <translation>
            <numerusform>%1 — 試行 %n 件</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: block type %2</source>
        <translation>%1: ブロックの種類 %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: pick %2, place %3, cue %4</source>
        <translation>%1: 把持 %2、配置 %3、指示 %4</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Trial</source>
        <translation>試行</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick</source>
        <translation>把持対象</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Place</source>
        <translation>配置先</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration [s]</source>
        <translation>長さ [s]</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Participant → block → trial (hover a trial for its full id)</source>
        <translation>参加者 → ブロック → 試行 (試行にポインターを合わせると完全な ID を表示)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The object the trial&apos;s cue asks to pick up</source>
        <translation>試行の指示で把持するオブジェクト</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the cue asks to put it down</source>
        <translation>指示で配置する場所</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length of the recording, in seconds</source>
        <translation>記録の長さ (秒)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelineLegend</name>
    <message>
        <location filename="../widgets/timeline/timeline_legend.cpp" line="+153"/>
        <source> (click to hide)</source>
        <translation> (クリックで非表示)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> (hidden; click to show)</source>
        <translation> (非表示; クリックで表示)</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelinePanel</name>
    <message>
        <location filename="../widgets/timeline/timeline_panel.cpp" line="+54"/>
        <source>AOI per object</source>
        <translation>オブジェクトごとの AOI</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>TPA per target</source>
        <translation>ターゲットごとの TPA</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GS (grasp state)</source>
        <translation>GS (把持状態)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Score per candidate</source>
        <translation>候補ごとのスコア</translation>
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
        <translation>把持対象</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>placeables</source>
        <translation>配置先</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>hands</source>
        <translation>手</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TPA per target — %1</source>
        <translation>ターゲットごとの TPA — %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GS (grasp state) — %1</source>
        <translation>GS (把持状態) — %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Score per candidate — %1</source>
        <translation>候補ごとのスコア — %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>pick %1 %2</source>
        <comment>segment: target, L/R hand</comment>
        <translation>把持 %1 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place %1 %2</source>
        <comment>segment: target, L/R hand</comment>
        <translation>配置 %1 %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>pick</source>
        <translation>把持</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hand-over</source>
        <translation>受け渡し</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>place</source>
        <translation>配置</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>score</source>
        <translation>スコア</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no intention model loaded</source>
        <translation>意図モデルが読み込まれていません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1
The line marks the threshold, %2.</source>
        <translation>%1
線はしきい値 %2 を示します。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TimelinePlot</name>
    <message>
        <location filename="../widgets/timeline/timeline_plot.cpp" line="+101"/>
        <source>time [s]</source>
        <translation>時間 [s]</translation>
    </message>
    <message>
        <location line="+152"/>
        <location line="+28"/>
        <source>threshold</source>
        <translation>しきい値</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>A candidate is predicted when its score exceeds %1.</source>
        <translation>スコアが %1 を超えた候補が予測されます。</translation>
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
        <translation>範囲外: %1 を超える曲線は %1 の位置に描画されます。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Off the scale: curves below %1 are drawn at %1.</source>
        <translation>範囲外: %1 を下回る曲線は %1 の位置に描画されます。</translation>
    </message>
</context>
<context>
    <name>intentscope::widgets::TrialAnalysisCache</name>
    <message>
        <location filename="../widgets/replay/trial_analysis_cache.cpp" line="+54"/>
        <source>The intention model cannot score this trial: %1</source>
        <translation>意図モデルはこの試行をスコア計算できません: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Features of %1 unavailable: %2</source>
        <translation>%1 の特徴量を利用できません: %2</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+66"/>
        <source>Try &apos;intentscope --help&apos; for more information.</source>
        <translation>詳しくは &apos;intentscope --help&apos; を実行してください。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Exit status:
  0  success
  1  a bad command line, or with --screenshot any problem (printed on stderr)
</source>
        <translation>終了ステータス:
  0  成功
  1  コマンドラインの誤り、または --screenshot でのあらゆる問題 (標準エラー出力に表示)
</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Replay and analyse pick/place intention studies.</source>
        <translation>把持・配置の意図のスタディを再生し、分析します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Display this help and exit.</source>
        <translation>このヘルプを表示して終了します。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Print the version and exit.</source>
        <translation>バージョンを表示して終了します。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open the study in &lt;dir&gt;, or &apos;demo&apos; for the built-in simulated study.</source>
        <translation>&lt;dir&gt; のスタディを開きます (&apos;demo&apos; は組み込みのシミュレーションスタディ)。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select trial &lt;id&gt;.</source>
        <translation>試行 &lt;id&gt; を選択します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seek to &lt;seconds&gt; of the trial.</source>
        <translation>試行の &lt;seconds&gt; 秒の位置へ移動します。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score with the intention model &lt;file&gt; (from intentscope-cli train).</source>
        <translation>意図モデル &lt;file&gt; (intentscope-cli train で作成) でスコアを計算します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the &lt;hand&gt; in the timelines: acting, left or right.</source>
        <translation>タイムラインに &lt;hand&gt; を表示します: acting、left、right のいずれか。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw the grippers with mesh &lt;file&gt;.</source>
        <translation>グリッパーをメッシュ &lt;file&gt; で描画します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start in the participant&apos;s-eye view.</source>
        <translation>参加者の視点で起動します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Render the window into &lt;png&gt; and exit.</source>
        <translation>ウィンドウを &lt;png&gt; に描画して終了します。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Window size &lt;WxH&gt;, e.g. 1400x860 (with --screenshot 1600x1000 unless given).</source>
        <translation>ウィンドウのサイズ &lt;WxH&gt;、例: 1400x860 (--screenshot では指定がなければ 1600x1000)。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The study folder to open, the same as --open DIR.</source>
        <translation>開くスタディのフォルダー (--open DIR と同じ)。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>one study folder at most, got %1</source>
        <translation>スタディのフォルダーは 1 つまでです (指定: %1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>give the study as DIR or with --open, not both</source>
        <translation>スタディは DIR か --open のどちらか一方で指定してください</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>--size expects WxH (at least 320x240), got &quot;%1&quot;</source>
        <translation>--size には WxH (320x240 以上) を指定してください (指定: &quot;%1&quot;)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>--hand expects acting, left or right, got &quot;%1&quot;</source>
        <translation>--hand には acting、left、right のいずれかを指定してください (指定: &quot;%1&quot;)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>--time expects seconds, got &quot;%1&quot;</source>
        <translation>--time には秒数を指定してください (指定: &quot;%1&quot;)</translation>
    </message>
</context>
</TS>
