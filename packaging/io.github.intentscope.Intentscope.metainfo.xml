<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show for Intentscope
     (docs/PACKAGING.md). The launchable is intentscope.desktop because that
     is the application id the window reports (Qt derives it from the
     program's name), so the launcher and the running window stay one. -->
<component type="desktop-application">
  <id>io.github.intentscope.Intentscope</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Intentscope</name>
  <summary>Estimate pick and place intentions from gaze and hand motion</summary>
  <summary xml:lang="de">Greif- und Ablege-Intentionen aus Blick und Handbewegung schätzen</summary>
  <summary xml:lang="ja">視線と手の動きから把持・配置の意図を推定</summary>
  <description>
    <p>
      Intentscope estimates what a teleoperator is about to do — pick an
      object or place it at a location, with either hand — from natural eye
      gaze and hand motion, early enough for a shared-control robot to assist.
    </p>
    <p>Researchers use it to:</p>
    <ul>
      <li>replay a trial in 3D with the gaze ray, the looked-at object and the predicted hand paths</li>
      <li>follow the gaze, hand-motion and log-likelihood timelines of each trial</li>
      <li>label and relabel pick and place segments, with undo and autosave</li>
      <li>train the intention models in the background and inspect confusion matrices, F1 scores and earliness plots</li>
      <li>export figures (PNG, SVG, PDF), data (CSV) and trained models (JSON)</li>
    </ul>
    <p>
      A built-in simulated study lets the tool be tried without recordings.
      The command-line program intentscope-cli runs the same engine in batch.
    </p>
  </description>
  <launchable type="desktop-id">intentscope.desktop</launchable>
  <provides>
    <binary>intentscope</binary>
    <binary>intentscope-cli</binary>
  </provides>
  <screenshots>
    <screenshot type="default">
      <caption>A simulated trial replayed in 3D beside its gaze and hand-motion timelines</caption>
      <image type="source" width="1600" height="1000">https://raw.githubusercontent.com/intentscope/intentscope/main/packaging/screenshots/replay.png</image>
    </screenshot>
  </screenshots>
  <keywords>
    <keyword>eye tracking</keyword>
    <keyword>gaze</keyword>
    <keyword>teleoperation</keyword>
    <keyword>intention</keyword>
    <keyword>HMM</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
</component>
