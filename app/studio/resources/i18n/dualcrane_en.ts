<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
    <context>
        <name>dualcrane::AnimationView</name>
        <message>
            <source>Back to the start</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Playback speed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Overlay</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Draw both runs in one view: shaped solid, unshaped as a ghost</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Pause</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Play</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No valid crane geometry to draw</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>At rest — no simulation yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>x [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>y [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source> (ghost)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>rope %1: %2 m (%3 m)</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::CalibrationPage</name>
        <message>
            <source>Set the case&apos;s crane and design to the identified one: rope length, swing damping and the recommended shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Apply is locked: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no calibration result yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no shaper could be evaluated on the identified plant</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the case is locked while the drives are armed or moving: disarm first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Applied to the case: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration not applied: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a calibration is in progress</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the drives must be armed (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no valid case yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>trolley 1 has no swing sensor configured, so the swing cannot be measured (the built-in simulated drives and the shipped drivesim files have one)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Locked: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ready: the test move can run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not ready to calibrate: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not started: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Choosing the test move…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no test move: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not started: the drives are no longer armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>(no test move within the travel is predicted to leave %1°; the identification may refuse)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the test move did not complete (%1): nothing identified</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the test move wrote no run log: nothing to identify</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Identifying the swing and ranking the shapers…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nothing identified: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Identified. Recommended: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Identified; no shaper meets the threshold.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;Period&lt;/b&gt; %1 ± %2 s (natural %3 s; the case&apos;s model: %4 s)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;Damping&lt;/b&gt; ζ = %1 ± %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;Rope length&lt;/b&gt; %1 m explains it (the case: %2 m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Amplitude %1°, fit RMS %2°, %3 readings from %4 s to %5 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;: lag not identified (the run log has no reference columns)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the test move did not excite the lag enough to identify it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;: speed lag %2 ms, dead time %3 ms (fit RMS %4 %); the drives file says %5 and %6 ms</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>set drives[%1].speed.speed_lag_ms = %2 and dead_time_ms = %3 in the drives file</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 ✔ recommended</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration: %1 Rope length %2 m explains the period %3 s.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Apply to the case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export CSV…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export report…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The dated record of this calibration (JSON, and a PDF beside it): who and what, the test move, the fit, the shaper table, the recommendation and what Apply changed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save commissioning record…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Worst over ± period</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Delay</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 predicted by the case&apos;s model</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 measured</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 fitted (free swing)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>time into the test move [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 swing [deg]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>There is no calibration result to export yet.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Case: rope length %1 m, trolley spacing %2 m, period %3 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Test move: %1 m at %2 m/s, %3 m/s², then %4 s of free swing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Identified: period %1 ± %2 s, damping %3 ± %4</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plant: rope length %1 m explains the natural period %2 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export calibration CSV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>CSV files (*.csv)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration CSV written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration CSV not written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export calibration report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>PDF document (*.pdf);;PNG image (*.png)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration report written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no calibration to record</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning record not written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning record written: %1 (and its PDF)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning record (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save commissioning record</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration report not written: %1</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>%n row(s) without an angle reading skipped</source>
            <translation>
                <numerusform>%n row without an angle reading skipped</numerusform>
                <numerusform>%n rows without an angle reading skipped</numerusform>
            </translation>
        </message>
        <message>
            <source>the fit leaves %1 times the sensor noise: another motion is mixed into the swing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the fitted and the zero-crossing periods differ by %1 %: the swing is not one damped oscillation (two modes, sensor spikes, a disturbance or the move inside the window)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the trolleys move inside the window (t = %1): the swing is not free there and its period is biased</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No shaper could be evaluated on this plant.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the shortest delay (%2) whose worst-case residual (%3) is within %4.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No shaper keeps the worst case within %1; %2 leaves the least (%3): measure longer to narrow the period, or slow the move.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plan test move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plans an unshaped test move as the next motion (Start in the Move panel runs it), then the free swing recorded and identified</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Test move planned: unshaped trapezoid, %1 m at %2 m/s, %3 m/s²; then %4 s of free swing recorded. Review it in the Move panel and press Start.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Test move running: %1 m, then %2 s of free swing recorded…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The test move was not run: another motion was chosen.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::ComparisonModel</name>
        <message>
            <source>Could not be simulated: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>A rope goes slack (tension ≤ 0).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1max
[°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1res
[°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ3max
[°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Delay
[s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>F min
[kN]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>F max
[kN]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Largest |θ1 − θ1d| over the whole run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Largest |θ1 − θ1d| once both trolleys have stopped (speed ≤ 1 mm/s).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Largest payload tilt |θ3| over the whole run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time the shaper adds to the move: its last impulse time.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>F min: the smallest hook load (rope tension) of either crane.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>F max: the largest hook load (rope tension) of either crane.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The input shaper; the chosen one in bold. Double-click or press Enter on a row to use that shaper.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not rated: give the cranes&apos; rated loads in the case&apos;s Ratings.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane %1: peak hook load %2 kN ÷ (rated load %3 kN × derating %4) = %5 %</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>U1
[%]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>U2
[%]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>U%1: crane %1&apos;s utilisation, its largest hook load ÷ (rated load × tandem derating), as the lift plan gives it; above 100 % it exceeds its limit. Blank when the cranes are not rated.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DesignPanel</name>
        <message>
            <source>Damping ratio</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Damping of the swing the shaper is designed for; 0 for ropes in air.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tolerable vibration</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual vibration the EI family accepts at the design frequency, in exchange for a wider insensitive band (the paper uses 10 %).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Period model</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Oscillation period (plant):</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Input shaper applied to both trolleys&apos; reference trajectory.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Which period the shaper is designed for.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Design for nominal values that differ from the plant</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Design the shaper for these crane values while simulating the plant above, to see how robust the shaper is to parameter errors (the paper&apos;s Table 2).</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveAdapter</name>
        <message>
            <source>the drive settings changed while the plan was being checked</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the plan cannot be checked: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disconnect the drives before changing their settings.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drive settings refused: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connecting both drives…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arming both drives…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop: quick stop sent to both drives.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed by the operator: quick stop sent to both drives; arming is locked until Fault reset.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: done.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 refused: %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Move completed: max tracking error %1 mm, max spacing error %2 mm, %3 cycles (%4 late).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start refused by the limit check, nothing was sent:</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Move not completed (%1): %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disconnect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disarm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault reset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>New drive settings: %1 is carried over; fault reset after connecting.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arm refused: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disarming both drives (no quick stop)…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no drives connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start refused: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run log: %1 (kept as %2 when the move ends)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop: nothing connected, nothing to stop.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed: the drive settings are invalid, so nothing is connected and nothing can move.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed: nothing is connected, so nothing was moving. The stop is latched: after connecting, Fault reset before arming.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed: connecting cancelled; the stop is latched until Fault reset.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed by the operator: quick stop sent; %1 does not answer (its link is down), its own watchdog has to stop it. Arming is locked until Fault reset.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed by the operator: neither drive answers (links down); only their own watchdogs can stop them. Arming is locked until Fault reset.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault reset of both drives…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run log written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run log kept: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>New simulated rig for the new settings: trolley 1 at %1 m, trolley 2 at %2 m.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No fault injected: %1 is not a connected simulated drive.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulator: fault 0x%1 injected on %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulator: %1&apos;s link dropped (it stops answering).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulator: %1 stalled (blocked, no fault raised).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Refused: %1 is not a connected simulated drive.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveConsole</name>
        <message>
            <source>Hold:</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Peak θ1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual (no hold)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual over %1 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hook %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hook %1 ≤ %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Runs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The run logs with their date, case, shaper and measured residual; open one to replay it against the model</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run record not written: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>After each motion both trolleys stand still under control this long, the swing recorded: the residual swing is fitted over it (half a swing period at least; a few periods for a figure to trust)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>measured</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>predicted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Jog</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Limit check: checking… (limits, predicted hook loads). Start is locked until the verdict is in.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the plan&apos;s check is still running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The drive settings and the simulated plant are locked while the drives are connected: Disconnect to change them.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The drive settings are refused: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Event log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>STOPPED (%1): %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Load drives file</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives files (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives file not loaded: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives file loaded: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save drives file</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives file saved: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives file not saved: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disconnect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault reset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulator faults (simulated drives, while connected)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>CiA 402 error code the drive reports (0x2310 continuous over-current)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault code</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>x%1 commanded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>x%1 actual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>time into the move [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>trolley position [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error [mm]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disconnect the drives before changing their settings.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No plan yet: a valid preview provides one.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The plan cannot be checked: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>x1 %1 → %2 m, x2 %3 → %4 m, %5 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Limit check: not possible. %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Limit check: passed. Every setpoint is within travel, speed and acceleration limits.</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>Limit check: REFUSED, %n violation(s). Start is locked.</source>
            <translation>
                <numerusform>Limit check: REFUSED, %n violation. Start is locked.</numerusform>
                <numerusform>Limit check: REFUSED, %n violations. Start is locked.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>the plan fails its limit check (%n violation(s))</source>
            <translation>
                <numerusform>the plan fails its limit check (%n violation)</numerusform>
                <numerusform>the plan fails its limit check (%n violations)</numerusform>
            </translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 drive</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>LINK DOWN</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault 0x%1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>status word %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>actual %1 m, commanded %2 m</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>missed replies: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>t = %1 / %2 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error %1 mm (max %2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connect refused: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start refused: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save event log…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Write the whole event log to a text file</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Disarm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Both drives back to ready to switch on, without a quick stop (nothing is latched)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Clears a latched stop: both drives through fault reset, confirmed by their status words</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Inject fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drop link</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stall</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Controller</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the preview predicts a slack rope (a hook load falls to %1 kN)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Predicted swing and hook loads: no preview yet.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1max %1, residual %2, hook load %3 … %4 kN</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Load check (%1): REFUSED, predicted slack rope. %2. Start is locked.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Load check (%1): passed, no slack rope. %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arming both drives…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Moving: the drives follow the plan shown.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stopping both trolleys…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ready to start</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not ready to start: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ready to arm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not ready to arm: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 of %2 cycles of this move ran late</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the latest cycle woke %1 ms late</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>⚠ Controller cycles late: %1. A drive quick-stops itself when no setpoint arrives for %2 ms (its watchdog).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Enable both drives; they hold where they stand</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 mm</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tracking error %1, speed %2 m/s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>status word %1, bits %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tracking error %1, speed %2 m/s (reference %3 m/s)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error —</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop reason: %1. %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Warning: %1 controller cycles late so far in this move (latest %2 ms late). Late cycles delay setpoints; a drive&apos;s watchdog stops it when they stay away too long.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save event log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Text files (*.txt);;All files (*)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Event log saved: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Event log not saved: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Arm refused: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Quick stop of both trolleys (a controlled stop, category 2: they decelerate and hold); latches until Fault reset when the drives were armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Clear the latched stop (%1) of both drives? Arming is possible again afterwards: make sure the cause is gone and nobody is under the load.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Other drives file…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;%1 latched&lt;/b&gt;: Fault reset to go on</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope length [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Spacing offset [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Swing damping ζ</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sensor noise σ [deg]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sensor bias [deg]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 predicted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 measured</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 swing [deg]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Live plot</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibrate</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning: a test move, the free swing identified, every shaper ranked on the crane as it is</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connect refused: the simulated plant: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulated plant (applied at the next connect)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plant differs from the case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The built-in simulated crane as it really is, unlike the case (as dualcrane-drivesim&apos;s --set, --swing-damping, --sensor-noise-deg and --sensor-bias-deg): what a calibration should find</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 cannot be planned: %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration test move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Case move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Go to target</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Go to x1 = %1 m</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Measured swing %1° (rest angle removed); hook loads %2 kN, %3 kN.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ropes measured %1 m, %2 m.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Measured swing: no swing sensor.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Measured swing: watching…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Next motion: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Next: %1 — %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Next: %1 — no plan</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Over the start limit %1°: settle the load before the next motion.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plan case move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plan settle</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Predicted swing and hook loads: computing…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Predicted: not possible (%1).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Predicted: θ1 up to %1°; hook load crane 1 %2 … %3 kN, crane 2 %4 … %5 kN.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Return to start</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Return to start x1 = %1 m</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Send the plan shown (%1) to both drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Settle</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Settle re-timed to the latest swing readings; checked again before it is sent.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Settle refused: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start: %1 — %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The case&apos;s move as the next motion again, instead of the one chosen</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The load swings more than a start allows: plan a settle move that cancels it as the next motion</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the settle cannot be planned: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Speeds</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Each converter&apos;s speed reference, as the controller sends it (dashed), beside the speed it reports (solid)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>rope %1 m; hoist at %2 m, commanded %3 m</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: </source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveNames</name>
        <message>
            <source>Not ready to switch on</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Switch on disabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ready to switch on</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Switched on</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Operation enabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Quick stop active</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault reaction active</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unknown state</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>disconnected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connecting</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>arming</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stopping</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stopped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>none</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>operator stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>drive fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>drive left operation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reply timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>link lost</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tracking error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>settle timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>run log failed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>another master</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>internal</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nothing connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop latched: fault reset first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not while running; stop first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not armed; arm first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not connected: the reset needs both drives to answer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not while %1; stop or disarm first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not while %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>swing limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>hook overload</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>rope length changed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tilt limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Both trolleys</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: position %2 at t = %3 is beyond the travel maximum %4</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: position %2 at t = %3 is below the travel minimum %4</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: speed %2 at t = %3 exceeds the maximum %4</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: acceleration %2 at t = %3 exceeds the maximum %4</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the trolley stands %2 from where the plan starts (allowed: within %3)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The start spacing differs from D by %1 (allowed: within %2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The commanded spacing x2 − x1 = %1 at t = %2: the trolleys would collide</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the plan cannot be run at t = %2 (no trajectory, not finite, or a hold or duration out of range)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>INFO</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>WARNING</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>FAULT</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>STOP</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>STATE</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>COMPLETED</source>
            <comment>event log tag</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: predicted hook load %2 at t = %3 exceeds its limit %4 (rated load × derating)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: predicted slack rope, the hook load falls to %2 at t = %3 (a gentler move or a shaper keeps it taut)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the plan does not end at standstill (%2 at its end)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The model cannot predict this plan&apos;s hook loads, so it does not run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the load swings %2 about its rest angle (allowed: %3): settle it first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The case hoists during the move, and no hoist is driven here: hoist before or after the move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The payload tilts %1 on the measured ropes (allowed: %2): level it with the hoists first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane %1: the rope measures %2, the plan is for %3: enter the rope lengths in the case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Travel min [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>CiA 402 cyclic synchronous position</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>CiA 402 profile velocity</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ABB Drives profile</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>PROFIdrive standard telegram 1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Travel max [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max speed [m/s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max accel. [m/s²]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tracking limit [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Spacing error limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cycle period</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Reference speed (100 %)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Ramp time</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Speed lag</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Dead time</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trim gain</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trim limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Position offset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Swing trip limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Start swing limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tilt limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Jog speed [m/s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope offset [m]</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveSettingsForm</name>
        <message>
            <source>Drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;Trolley %1&lt;/b&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulated (built-in)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Modbus TCP</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Modbus RTU</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>In-process simulator, no hardware</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>host</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>None</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Even</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Odd</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>unit </source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Limits</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Load drives file…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save drives file…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>A limit: changed only in commissioning mode (Drives tab), with the drives disconnected; each change is recorded.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>off</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolleys</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoists</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist drives (one per crane)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Each crane&apos;s hoist as a drive of its own, its rope following its position. Turned on here: the built-in simulator&apos;s, at the case&apos;s ropes.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;b&gt;Hoist %1&lt;/b&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>max</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope direction</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>as counted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reversed</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveSpeedForm</name>
        <message>
            <source>Scale [m/count]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Position sensor</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unit id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Register</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Width</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Direction</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Speed-reference drive</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>external</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Read the trolley&apos;s position from a sensor of its own (an absolute encoder, a laser distance meter) rather than the drive&apos;s position word</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the drive&apos;s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>16 bit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>32 bit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>as counted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reversed</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriveStateChip</name>
        <message>
            <source>Drives: not connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: connecting…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: connected, not armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: arming…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: ARMED</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: MOVING</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: stopping…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: STOPPED</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: E-STOP latched</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>State of both trolley drives. Click for the drive console.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drives: stop latched</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>T1 · T2 not connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>T%1 %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>LINK DOWN</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Stop: %1</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::DriverTexts</name>
        <message>
            <source>controller {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: link up</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: link lost ({1})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: link lost: {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: write failed: {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} rejected a write: {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: no valid reply for {1} cycles (missed_reply_cycles = {2})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} missed its reply deadline ({1}) in {2} consecutive cycles (allowed: fewer than missed_reply_cycles = {3}); last: {4}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} answers again</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: link is down</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: no fresh reply yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} is operation enabled by another master</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports {1}: fault reset first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports nothing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports {1} ({2})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports {1} (a stop not yet reset)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} is moving ({1}); arm only at standstill</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a disarm or fault reset is in progress</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a disarm is in progress</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot connect: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>already connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connect already running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot disconnect: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>disconnected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>arm already running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not ready to arm: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} (latched by {1})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} (latched by {1}: {2})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot disarm: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reset already running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot reset: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} does not answer; the reset must be confirmed by both drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} is operation enabled (another master may be moving it); nothing was written, reset once both drives are disabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} is moving ({1}); nothing was written, reset once both stand still</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>plan refused: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>plan refused: {0} (and {1} more)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot start: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a move is running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>move started: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>cannot jog: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a run is still reporting</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>another call waits for this run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nothing to jog: the command is 0 and the trolleys stand still</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>controller shut down</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>realtime priority {0} refused ({1}); running with normal scheduling</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} would come to rest at {1}, beyond drives[{2}].limits.travel_min_m = {3}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} would come to rest at {1}, beyond drives[{2}].limits.travel_max_m = {3}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog command {0} is not a number in -1..1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog refused: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog started ({0}, {1} impulses over {2}; at most {3}, {4})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no shaped stop: {0}; quick stop of both trolleys instead</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>shaped stop of both trolleys ({0}): {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>shaped stop of both trolleys ({0}): {1}; coming to rest at {2}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no jog command for {0} (jog_heartbeat_ms = {1}): input lost or released</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog held back to stop inside the travel limits: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>x1 = {0}, x2 = {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>both trolleys at rest after the shaped stop ({0}): quick stop, latched</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog at rest, holding at {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: measured hook load {1} exceeds its limit {2} (crane.rated_loads.{3} = {4} x crane.tandem_derating = {5}) by {6}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>crane {0}: predicted hook load {1} at t = {2} exceeds its limit {3}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog acceleration held to {0} (the drives allow {1}): at {1}, {2}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no jog: {0} with the payload hanging still</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no jog: even at {0}, {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>run log: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>run log write failed: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>shaped stop continues ({0})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>quick stop of both trolleys repeated ({0}): {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP latched; nothing connected, nothing sent ({0})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop: nothing connected ({0})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connect cancelled ({0}): {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connect cancelled: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>quick stop of both trolleys ({0}): {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>quick stop of both trolleys ({0}): {1}; no link is up</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>disarm interrupted: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reset interrupted: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>arming interrupted: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>standstill of both trolleys not confirmed within stop_timeout_ms = {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: standstill not confirmed (no reply); relying on its communication-loss watchdog</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports fault {1} (status {2})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} left operation enabled on its own: status {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} holds target {1}, which this controller did not write (nearest of ours {2} away): another master is writing to it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} holds target {1}, not the one this controller wrote to claim it: another master is arming it or holds it; nothing was enabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: its communication-loss timeout reads {1}, this controller wrote {2}: another master changed it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: tracking error {1} (actual {2}, commanded {3}) exceeds drives[{4}].limits.tracking_error_limit_m = {5}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: swing {1} (rope at {2}, at rest {3} for x2 - x1 = {4}) exceeds swing_limit_deg = {5}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>payload tilt {0} at rest on the measured ropes ({1}, {2}; x2 - x1 = {3}) exceeds tilt_limit_deg = {4}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: the rope measures {1}, the move was planned for {2} (rope_length_tolerance_m = {3}): a hoist moved during the move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing error (x2 - x1) - (x2_cmd - x1_cmd) = {0} (x2 - x1 = {1}) exceeds spacing_error_limit_m = {2}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the trolleys did not come to rest at their end positions within settle_timeout_ms = {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>move completed in {0}; max tracking error {1}, max spacing error {2}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>controller cycle ran {0} late (cycle {1})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: no setpoint acknowledged for {1}, its watchdog trips at {2}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}; {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>both drives did not reach operation enabled within arm_timeout_ms = {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} reports {1} while arming</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>both drives operation enabled, holding at {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>arm failed, both drives disabled again: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>disarmed: both drives ready to switch on</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>after the failed arm ({0}), a drive stayed operation enabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>on disarm, a drive stayed operation enabled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}: link lost during the reset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} still reports {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0} still reports {1} ({2})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop latch cleared: both drives confirm {0} / {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>fault reset: both drives confirm {0} / {1}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>fault reset not confirmed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>fault reset not confirmed: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>{0}; the stop stays latched</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop latched: {0}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>operator stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>emergency stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>operator stop (Stop button)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP pressed by the operator</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a stop latched before the drive settings changed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a stop latched before the drive settings changed ({0})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>trolley %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>none</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>operator_stop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>estop</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>drive_fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>drive_state_lost</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>reply_timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>link_lost</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tracking_error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>spacing_error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stop_timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>settle_timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>log_failed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>foreign_master</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>swing_limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>internal</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jog_timeout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>hook_overload</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>rope_changed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>tilt_limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connecting</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>connected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>arming</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>armed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stopping</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>stopped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>jogging</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>decelerating</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Generic error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Continuous over-current</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Short circuit / earth leakage</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mains over-voltage</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mains under-voltage</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>DC link over-voltage</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>DC link under-voltage</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Excess temperature device</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Excess temperature drive</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Data storage (EEPROM) fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Motor blocked</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Incremental sensor 1 fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Heartbeat/life guard error (communication loss)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Following error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Reference limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Manufacturer-specific fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unknown fault</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no hoist drives to jog: the drives file has no drive with &quot;role&quot;: &quot;hoist&quot;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>hoist %1</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::Export</name>
        <message>
            <source>Unknown image type &quot;%1&quot;: use .png or .pdf.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Could not write %1.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::FieldEditor</name>
        <message>
            <source>time of impulse %1 (%2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>amplitude of impulse %1 (%2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>sum of the amplitudes (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>value</source>
            <comment>in 0 &lt; value &lt;= 5</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 = %2 is not a finite number (allowed: %3)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 = %2 is out of range (allowed: %3)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Allowed: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>“%1” is outside what the field can hold</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the field was left empty</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>“%1” is not a number</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1; the field keeps %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Enter or leaving the field applies a typed value; a decimal comma is read as a point.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::HoistGroup</name>
        <message>
            <source>Phase, trimmed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Phase only</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fixed times</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist during the move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Both ropes change their length during the move (move.hoist); the shaper follows the swing&apos;s period as it changes.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist profile</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper while hoisting</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>How the shaper&apos;s impulses follow the ropes (shaper.rope_schedule). Phase, trimmed: spaced in the swing&apos;s phase as its period changes, then trimmed on the model of the move (the default). Phase only: not trimmed. Fixed times: the shaper for the starting ropes.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::ImpulseTable</name>
        <message numerus="yes">
            <source>%1 judged against T = %2 s: %n impulse(s), duration %3 s, insensitivity I(%4 %) = %5</source>
            <translation>
                <numerusform>%1 judged against T = %2 s: %n impulse, duration %3 s, insensitivity I(%4 %) = %5</numerusform>
                <numerusform>%1 judged against T = %2 s: %n impulses, duration %3 s, insensitivity I(%4 %) = %5</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1 judged against T = %2 s: %n impulse(s), duration %3 s, V = %4 % there, above %5 %: no insensitivity band</source>
            <translation>
                <numerusform>%1 judged against T = %2 s: %n impulse, duration %3 s, V = %4 % there, above %5 %: no insensitivity band</numerusform>
                <numerusform>%1 judged against T = %2 s: %n impulses, duration %3 s, V = %4 % there, above %5 %: no insensitivity band</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), duration %2 s; no period to judge it against</source>
            <translation>
                <numerusform>%1: %n impulse, duration %2 s; no period to judge it against</numerusform>
                <numerusform>%1: %n impulses, duration %2 s; no period to judge it against</numerusform>
            </translation>
        </message>
        <message>
            <source>Time [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Amplitude</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped: one impulse of 1 at t = 0, no delay.</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>%1 for T = %2 s: %n impulse(s), duration %3 s, insensitivity I(%4 %) = %5</source>
            <translation>
                <numerusform>%1 for T = %2 s: %n impulse, duration %3 s, insensitivity I(%4 %) = %5</numerusform>
                <numerusform>%1 for T = %2 s: %n impulses, duration %3 s, insensitivity I(%4 %) = %5</numerusform>
            </translation>
        </message>
        <message>
            <source>Add impulse</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Append an impulse %1 s after the last one; give it its amplitude (the amplitudes must sum to 1).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Remove impulse</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Remove the selected impulse (the last one when none is selected).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Double-click a cell to edit it: times ascending from 0 s, amplitudes positive and summing to 1.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::InertiaDialog</name>
        <message>
            <source>Payload inertia from a rectangular block</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mass &lt;i&gt;m&lt;/i&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Width &lt;i&gt;w&lt;/i&gt; (along the rail)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Height &lt;i&gt;h&lt;/i&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;i&gt;J&lt;/i&gt; = &lt;i&gt;m&lt;/i&gt;(&lt;i&gt;w&lt;/i&gt;² + &lt;i&gt;h&lt;/i&gt;²)/12</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Proposed: ropes fastened at the block&apos;s top corners, so w = 2a and h = 2b.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::MainWindow</name>
        <message>
            <source>Calibration applied: %1.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 %2 → %3</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>shaper %1 → %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nothing changed, the case already has the identified crane</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), no period to judge it against (%2 gives none) · adds %3 s</source>
            <translation>
                <numerusform>%1: %n impulse, no period to judge it against (%2 gives none) · adds %3 s</numerusform>
                <numerusform>%1: %n impulses, no period to judge it against (%2 gives none) · adds %3 s</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), judged against T = %2 (%3) · adds %4 s</source>
            <translation>
                <numerusform>%1: %n impulse, judged against T = %2 (%3) · adds %4 s</numerusform>
                <numerusform>%1: %n impulses, judged against T = %2 (%3) · adds %4 s</numerusform>
            </translation>
        </message>
        <message>
            <source>The translation for %1 is not available.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Open configuration</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;File</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Open &amp;preset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Open &amp;recent</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Export</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;View</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Language</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Help</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Open…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Open a configuration (the CLI&apos;s JSON format) — %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Save</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save the configuration — %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save &amp;as…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export &amp;plot…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save the plot on the current tab as PNG or PDF</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export &amp;data (CSV)…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save both simulated runs sample by sample as CSV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export comparison &amp;table (CSV)…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export &amp;lift plan (PDF)…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export lift plan</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>PDF document (*.pdf)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The case has invalid fields: correct them before planning the lift.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Quit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP   Esc · F12</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Emergency stop: quick-stops both trolleys at once.
Esc in this window, F12 anywhere in the application (also in dialogs).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Go to the &amp;parameters</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Keyboard shortcuts</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;About dualcrane studio</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Results</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane (plant)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper design</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Move and simulation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Chosen shaper against the unshaped move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>All shapers for this case (cf. paper Table 1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Double-click or press Enter on a row to use that shaper.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Trolley</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Swing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Se&amp;nsitivity</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Animation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Robustness</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley position, velocity and acceleration, unshaped and shaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope angles and payload tilt, as deviations from equilibrium</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope tensions: each crane&apos;s hook load</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual vibration of the shaper against frequency error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The two trolleys, ropes and payload to scale, playing the simulation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sweeps of plant-parameter errors against a fixed design</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Connect, arm and run the move on the drives (simulated by default)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;, &lt;b&gt;F12&lt;/b&gt;&lt;/td&gt;&lt;td&gt;E-STOP: quick-stop both trolleys (F12 works in dialogs too)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+O&lt;/b&gt; / &lt;b&gt;Ctrl+S&lt;/b&gt; / &lt;b&gt;Ctrl+Shift+S&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Open / save / save as&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Export the current plot (PNG, PDF)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Export the data (CSV)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1&lt;/b&gt; … &lt;b&gt;Ctrl+7&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Trolley, swing, hook loads, sensitivity, animation, robustness, drives&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Go to the parameters&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;, &lt;b&gt;↑&lt;/b&gt;/&lt;b&gt;↓&lt;/b&gt;, &lt;b&gt;PgUp&lt;/b&gt;/&lt;b&gt;PgDn&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Next field, step the value, step ×10&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Enter&lt;/b&gt; on a table row&lt;/td&gt;&lt;td&gt;Use that shaper&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Double-click a plot&lt;/td&gt;&lt;td&gt;Fit it again after zooming (wheel) or panning (drag)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F1&lt;/b&gt;&lt;/td&gt;&lt;td&gt;This list&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Keyboard shortcuts</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>About dualcrane studio</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&lt;h3&gt;dualcrane studio %1&lt;/h3&gt;&lt;p&gt;Moves one heavy payload with two overhead cranes, with input shaping after Lu, Wu, Fang and Sun (2018).&lt;/p&gt;&lt;p&gt;Licensed under the GNU GPL, version 3 or later.&lt;/p&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Opened %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Could not open %1:
%2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not saved: fix the marked values first.
%1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Could not save %1:
%2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Saved %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The current tab has no plot to export.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>There is no preview to export yet.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unsaved changes</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The configuration has unsaved changes. Save them first?</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Configurations (*.json);;All files (*)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Save configuration</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Configurations (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export plot</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Choose a tab with a plot first (Ctrl+1 … Ctrl+4).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>PNG image (*.png);;PDF document (*.pdf)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Exported %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export data</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>CSV (*.csv)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Export comparison table</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Open preset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>(none embedded)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>untitled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1[*] — dualcrane studio</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The plots show the last valid input until the marked values are fixed.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The preview could not be computed: %1</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>✖ %n value(s) refused — showing the last valid case</source>
            <translation>
                <numerusform>✖ %n value refused — showing the last valid case</numerusform>
                <numerusform>✖ %n values refused — showing the last valid case</numerusform>
            </translation>
        </message>
        <message>
            <source>✖ Preview failed — showing the last valid case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>● Computing…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>✔ Valid</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Periods: —</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plant period: exact %1 · eq. 16 %2 · pendulum %3</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 designed for T = %2 (%3) · adds %4 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>preview %1 ms</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Impulses of the chosen shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The case is locked while the drives are armed or moving.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP (%1): nothing connected, nothing was moving; latched for the next connect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP (%1): quick stop sent; a drive whose link is down is left to its own watchdog</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>E-STOP (%1): quick stop sent to both drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 (design)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: typed value not applied yet (Enter applies it)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: typed text refused</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 refused</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the preview failed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no preview yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the preview of the edited case is still being computed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Case locked while the drives are armed or moving: the preview is what they follow. Disarm, or stop, to edit.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not closed: the drives are armed or moving. Stop or disarm them first.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not opened: the drives are armed or moving and follow the case shown. Stop or disarm them first.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;E-STOP (F12 works anywhere)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Reset la&amp;yout</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Case</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>R&amp;esults</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoo&amp;k loads</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Dr&amp;ives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration not applied: the case is locked while the drives are armed; disarm first.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>A preset is loaded to start from: edit it, pick another (File ▸ Open preset) or open a case; the preview follows every edit, and the Drives tab runs it on the simulated crane.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designed sequence not applied: the case is locked while the drives are armed; disarm first.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designed sequence not applied: %1</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>The designed sequence is the case&apos;s shaper now (custom, %n impulse(s)).</source>
            <translation>
                <numerusform>The designed sequence is the case&apos;s shaper now (custom, %n impulse).</numerusform>
                <numerusform>The designed sequence is the case&apos;s shaper now (custom, %n impulses).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>dualcrane::MetricsPanel</name>
        <message>
            <source>A rope goes slack (tension ≤ 0): the model no longer holds.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Constraint residual %1 m: the simulation is not trustworthy.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max constraint residual %1 m · shaper adds %2 s · preview %3 ms</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Change</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Swing θ1max</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual θ1res</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tilt θ3max</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual θ3res</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Move ends</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hook load min</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hook load max</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Showing the last valid input: the edited values are refused (see the marked fields).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Utilisation U1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Utilisation U2</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::MovePanel</name>
        <message>
            <source>Travel</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>End position of x(t) = α(1 − e^(−βt²)).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rate</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>How quickly x(t) = α(1 − e^(−βt²)) rises.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Distance</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Travel of both trolleys.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max velocity</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cruise speed; a short move may not reach it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max acceleration</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Acceleration and deceleration limit.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Max jerk</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rate of change of acceleration (S-curve).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulated time</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Length of the simulation; long enough to see the residual swing.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Output step</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Spacing of the plotted samples (the integrator picks its own steps).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Constant acceleration, cruise, constant deceleration.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Seven segments with limited jerk.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Profile</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Reference trajectory of both trolleys, before shaping.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::Names</name>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ZV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ZVD</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ZVDD</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>EI</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>2-hump EI</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>3-hump EI</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>MZV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Three-equal</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The reference trajectory as it is, without shaping.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Zero vibration: two impulses, the shortest delay (T/2), least robust.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Zero vibration and derivative: three impulses over one period.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ZVD with a second derivative constraint: four impulses, 1.5 periods.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Extra insensitive: residual vibration allowed up to Vtol at the design frequency, for a wider band.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Two-hump extra insensitive: wider band, 1.5 periods.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Three-hump extra insensitive: widest band, two periods.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Modified zero vibration: three impulses, shorter than ZVD, less robust.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The paper&apos;s &quot;complex&quot; shaper: three equal impulses at 0, T/3 and 2T/3.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Exact (linearised model)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Paper eq. 16</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Single pendulum</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>exact</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>pendulum</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Exponential (paper)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trapezoidal velocity</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>S-curve (jerk-limited)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Custom</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Impulses of your own (shaper.times, shaper.amplitudes), edited in the impulse table or from a file, e.g. one dualcrane design wrote. Chosen without any, it starts from the shaper shown.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::NumberText</name>
        <message>
            <source>“%1” has more than one separator: type the number without thousands separators, with one decimal point (e.g. 1234.5)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>“%1” is not a number</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>“%1” is ambiguous: is the comma a decimal point or a thousands separator? Type it with a point (e.g. %2) or without separators (e.g. %3)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>“%1” is out of range</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::ParamTable</name>
        <message>
            <source>Rope length</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Length of each of the two hoist ropes, trolley to attachment point.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope length (crane 2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane 2&apos;s rope, trolley to attachment point; the same as crane 1&apos;s unless set apart.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Attachment half-span</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Half the distance between the two rope attachment points A1, A2 on the payload.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Centre-of-mass offset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Distance of the payload&apos;s centre of mass from the line A1A2, positive away from the trolleys (below the line when the payload is level).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley spacing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Distance x2 - x1 between the two trolleys at rest.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Payload mass</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mass of the payload carried by both cranes.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Payload moment of inertia</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Moment of inertia of the payload about its centre of mass (the paper&apos;s model has J = 0).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley 1 mass</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mass of trolley 1; enters only its drive force.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Trolley 2 mass</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Mass of trolley 2; enters only its drive force.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Gravity</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Gravitational acceleration.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope length after hoisting (crane 1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rope length after hoisting (crane 2)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane 1&apos;s rope length at the end of the hoist.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane 2&apos;s rope length at the end of the hoist.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist speed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Speed limit of each rope&apos;s change of length.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist acceleration</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Acceleration limit of each rope&apos;s change of length.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist jerk</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Jerk limit of the S-curve hoist profile.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hoist start</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>When the hoists start, counted from the start of the move.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane 1 rated load</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Crane 2 rated load</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rated load of crane 1 (its hook); with tandem_derating the limit of its hook load.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rated load of crane 2 (its hook); with tandem_derating the limit of its hook load.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tandem derating</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Fraction of its rating each crane may carry in the tandem lift (0.75-0.8 is common).</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::ParameterPanel</name>
        <message>
            <source>Compute J for a rectangular block: J = m (w² + h²) / 12</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Inertia of a rectangular block</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Block…</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::PeriodDisplay</name>
        <message>
            <source>design %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Exact (linearised)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Paper eq. 16</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Single pendulum</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Small-swing period of the full one-degree-of-freedom model, linearised about its equilibrium; includes the payload inertia J.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The paper&apos;s approximation (eq. 16): equal trolley speeds, θ1 ≈ −θ2, θ3 ≈ 0, J = 0.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>2π √(l/g): what a single-crane shaper would assume.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>n/a</source>
            <comment>no period</comment>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16 has no real value here (a square root of a negative number)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16 has no meaning here: its numerator is %1 m ≤ 0 (the centre of mass is at or beyond the payload&apos;s centre of rotation); use the exact period</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16 assumes small rope angles, but θ1 = %1° at rest</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16 ignores the payload inertia J = %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>eq. 16 gives %1, the exact period %2 (%3 %)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>; </source>
            <comment>between the reasons of the eq. 16 note</comment>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::Presets</name>
        <message>
            <source>Paper simulation (§4.1: l = 10 m, D = 6 m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Paper experiment (§4.2: l = 1 m, D = 0.63 m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Travel while hoisting (ropes 10 → 6 m, D = 6 m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Simulated drives, in-process (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drive simulator over Modbus TCP (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Drive simulator over Modbus RTU (%1)</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::RatingGroup</name>
        <message>
            <source>Ratings</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cranes rated</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Checked: each crane&apos;s rated load (crane.rated_loads) holds its hook load to rated load × derating in the plots, the comparison table and the checks before a move. Unchecked: the cranes are not rated and no hook load is checked.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>What each crane may carry in the tandem lift: its rated load and the tandem derating.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Locked: changed only in commissioning mode (Drives tab), with the drives disconnected; each change is recorded.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::RecentFiles</name>
        <message>
            <source>(none)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>&amp;Clear list</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::RobustDesignPanel</name>
        <message>
            <source>Residual limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Add at least one uncertain parameter.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Row %1: %2 is already in the box (each parameter once).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Row %1 refused: %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No valid configuration yet: nothing to design for.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not designed: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designing over %1…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Design cancelled. The case is unchanged.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Design failed: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designed in %1 s (%2 simulations): %3 impulses, %4 s, worst residual %5° on the %6 grid; the period spans %7 to %8 s over the box.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>failed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>yes</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No sequence found keeps the worst residual within %1° on the grid; the best reaches %2°.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The designed sequence (%1 s) meets %2°; no classical shaper does on this box.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 s: shorter than the shortest classical shaper within the limit, %2 (%3 s, worst %4°).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 s: none is shorter than the shortest classical shaper within the limit, %2 (%3 s, worst %4°).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The width as a percentage of the case&apos;s value, or absolute in the parameter&apos;s unit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Worst: the largest residual swing θ1 on the verification grid of the box; every classical shaper designed at the case&apos;s values, on the same grid</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Restart design</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Design</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Robust design</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The shortest impulse sequence whose residual swing stays within the limit anywhere in the box, checked on the full model with the case&apos;s move.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Parameter</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Given as</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Width</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>± %</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>± absolute</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Add parameter</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Remove parameter</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cancel</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Use as the case&apos;s shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Amplitude</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Duration [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Worst [°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>≤ limit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Choose the uncertain parameters and press Design.</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::RobustnessPanel</name>
        <message>
            <source>a whole number, %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sweep (plant errors, design fixed at nominal)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>to</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>steps</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Parameter</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Range</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Second parameter (2-D map)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Parameter 2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Range 2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Metric</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>All shapers (1-D)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run sweep</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cancel</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>1-D sweep</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>2-D map</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Choose what to sweep and press Run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The configuration changed: press Run to sweep it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: the range must go from a lower to a higher value (%2 to %3).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No valid configuration yet: nothing to sweep.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The two sweep parameters must differ.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Invalid second parameter.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sweeping %1 point(s)…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cancelling…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sweep failed: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Cancelled. The plots still show the previous sweep.</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>%n point(s) in %1 s.</source>
            <translation>
                <numerusform>%n point in %1 s.</numerusform>
                <numerusform>%n points in %1 s.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n point(s) could not be simulated (left blank), e.g.: %1</source>
            <translation>
                <numerusform>%n point could not be simulated (left blank), e.g.: %1</numerusform>
                <numerusform>%n points could not be simulated (left blank), e.g.: %1</numerusform>
            </translation>
        </message>
        <message>
            <source>Restart sweep</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run a sweep to see how each shaper copes with plant errors</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Tick “Second parameter” and run a sweep for a 2-D map</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nominal %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 vs %2 (design at nominal)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>nominal</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1, %2 shaper (design at nominal)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Designed sequence</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1, designed sequence</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sweep</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Robust design</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::SensitivityPlot</name>
        <message>
            <source>ω/ωr = %1, V = %2 %</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Frequency ratio ω / ωr (plant / reference)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 shaper: no period to judge it against</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 shaper: sensitivity around T = %2 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Sensitivity of the %1 shaper: residual vibration against frequency error</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Frequency ratio ω / ωd (plant / design)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual vibration V [%]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Other shapers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Operating point</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>ω/ωd = %1, V = %2 %</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The plant&apos;s period along the hoist (exact, linearised)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time along the move [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Period T [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Rest angle θ1 [°]</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::SoftModal</name>
        <message>
            <source>%1 already exists. Replace it?</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::SpeedTraces</name>
        <message>
            <source>v%1 reference</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>v%1 actual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>trolley speed [m/s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>time into the move [s]</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::SwingPlot</name>
        <message>
            <source>Swing: deviation from equilibrium (θ1d = %1°, θ2d = %2°, θ3d = %3°)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 − θ1d [°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ2 − θ2d [°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ3 − θ3d [°]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time t [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>residual swing after %1 s</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::TensionPlot</name>
        <message>
            <source>Hook loads — ⚠ a rope goes slack (tension ≤ 0)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hook loads: rope tensions of crane 1 and crane 2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Static load</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Measured by the drives</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>T1 [kN]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>T2 [kN]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time t [s]</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::TrolleyPlot</name>
        <message>
            <source>Trolley motion (both trolleys follow the same displacement)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Unshaped reference</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Position x [m]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Velocity v [m/s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Acceleration a [m/s²]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Time t [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>shaped move ends %1 s</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>unshaped ends %1 s</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::RunHistoryPanel</name>
        <message>
            <source>Residual swing predicted %1, measured %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>No run logs in %1 yet: every move writes one.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Replaying %1 against the model…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 cannot be replayed: %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 replayed against the model: measured θ1 differs from the model&apos;s by %2° RMS, %3° at most.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>(No record of its case: the paper&apos;s crane.)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Date</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Case · motion</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Measured residual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Refresh</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Replay against the model</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 model (replayed)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 measured</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>time [s]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>θ1 [deg]</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::CommissioningBox</name>
        <message>
            <source>off</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning mode</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Enter commissioning mode? The drive limits, the swing limits and the cranes&apos; rated loads become editable while the drives are disconnected. Each change is recorded with its old and new value and the time, for the commissioning record.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning mode entered: limits and rated loads are editable.</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>Commissioning mode left: limits and rated loads are locked (%n change(s) recorded).</source>
            <translation>
                <numerusform>Commissioning mode left: limits and rated loads are locked (%n change recorded).</numerusform>
                <numerusform>Commissioning mode left: limits and rated loads are locked (%n changes recorded).</numerusform>
            </translation>
        </message>
        <message>
            <source>Commissioning: %1 changed from %2 to %3.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Leave commissioning mode</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Enter commissioning mode…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Not while the drives are armed or moving.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Limits locked: the drive limits, the swing limits and the cranes&apos; rated loads are changed only in commissioning mode.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning mode: the limits and rated loads are editable; each change is recorded for the commissioning record (Calibrate → Save commissioning record…).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Commissioning mode: disconnect the drives to edit the limits and rated loads.</source>
            <translation type="unfinished" />
        </message>
        <message numerus="yes">
            <source>%n change(s) recorded:</source>
            <translation>
                <numerusform>%n change recorded:</numerusform>
                <numerusform>%n changes recorded:</numerusform>
            </translation>
        </message>
        <message>
            <source>Commissioning</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::CalibrationVerification</name>
        <message>
            <source>no calibration applied yet</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>a verification move is planned or running</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the drives must be armed (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>watching the load&apos;s swing for a period first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>the load swings %1° and rests only below %2°: settle it first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Verification move (old config)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Verification move (calibrated config)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 not planned: %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Planning the %1…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 not planned: %2</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 planned: %2 m with %3, then held %4 s. Review it in the Move panel and press Start.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibration: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 running; its residual swing is measured over the hold…</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The %1 was not run: another motion was chosen.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>did not complete (%1)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>no residual swing measured over the hold</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1 not measured: %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>%1: residual swing %2°.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Verify again</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plans the move as the console&apos;s next motion; Start runs it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Locked: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Next: %1 — %2.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>not measured: %1</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Shaper</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Residual swing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Peak swing</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Old config</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Calibrated</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Verification</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Settle the load</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The console&apos;s settle as the next motion (Start runs it): a verification move starts from a load at rest</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>The case&apos;s move with the old config, then the same move with the calibrated one, each from a load at rest and held %1 s so its residual swing is measured: the commissioning record&apos;s before and after.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plan: old config</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Plan: calibrated config</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Run logs:</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>dualcrane::JogPanel</name>
        <message>
            <source>crane 2&apos;s hook</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>crane 1&apos;s hook</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>both hooks</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Raising %1 at %2 % of the hoist jog speed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Lowering %1 at %2 % of the hoist jog speed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hold to raise the chosen hooks (the ropes shorten)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hold to lower the chosen hooks (the ropes pay out)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hooks of</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>both cranes</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>crane 1 only</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>crane 2 only</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Which hooks ▲ / ▼ move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <source>Hold ▲ / ▼ or PgUp / PgDn to raise / lower both hooks (Shift: crane 1&apos;s only, Ctrl: crane 2&apos;s only); one hook alone is shaped, as it swings the load.</source>
            <translation type="unfinished" />
        </message>
    </context>
</TS>
