<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>LiftPlan</name>
    <message>
        <source>Tandem lift plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Commit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Config file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Config SHA-256</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drives file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drives SHA-256</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Identity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trapezoid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S-curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exponential</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload mass m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre of mass below the attachments b</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload inertia J</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attachment half-span a</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rope lengths l1, l2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rope angles at rest θ1, θ2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Payload attitude at rest θ3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trolley spacing D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak trolley speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move duration (shaped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The lift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>derating: each crane&apos;s dynamic peak at most its rated load × derating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>share + %1 %: each crane&apos;s rated load at least (1 + %2) × its dynamic peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crane 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crane 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rated load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limit (rating × derating)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static share</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dynamic peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utilisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rating the rule needs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Least hook load (slack rope if ≤ 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rope goes slack during the move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no rope goes slack during the move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cranes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utilisation = dynamic peak ÷ (rated load × derating).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Period judged against</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Impulses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added delay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted θ1max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted θ1res</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted θ3max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The shaper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed, acceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The drives</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quick stop of both drives at once; latched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shaped deceleration of both to rest, then quick stop; latched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hook overload, rope changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured hook load over rating × derating, or a measured rope off the plan's: shaped stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fault stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drive fault, lost link, tracking, spacing, swing limit, payload tilt: quick stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shutdown of both from rest, brakes hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive watchdog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the drive stops itself when the fieldbus falls silent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the drives do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Category</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checked by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lift director</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign-off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trolley trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shaped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unshaped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Swing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hook loads and limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limit, crane 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limit, crane 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shaper sensitivity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frequency ratio ω/ωd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual vibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Margin rule: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slack-rope check: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan verdict: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trolley spacing D [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rope length l [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Box: rope length %1 … %2 m (± %3 %), trolley spacing %4 … %5 m (± %6 m); the shaper as designed for the nominal plant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worst θ1res over the box: %1° at l = %2 m, D = %3 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest hook load over the box: %1 at l = %2 m, D = %3 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robustness map: θ1res [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Commissioning record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not named</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unshaped trapezoid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free swing recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Period (damped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Natural period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Damping ratio ζ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rope length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>config: %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude at the window&apos;s start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window, readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The identified swing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± one standard error; the rope length is the one whose natural period is the identified one, the config&apos;s other geometry kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no shaper could be evaluated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the shortest delay whose worst case is within %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: none keeps the worst case within %2; this one leaves the least</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worst case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapers on the identified plant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The config&apos;s move on the identified plant (period %1 s); worst case over %2 … %3 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibrated config was not written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied (old → new)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The verification moves were not run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before (config as given)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After (calibrated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured residual swing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured peak swing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The config&apos;s move (%1 m), each time from rest, then %2 s held still: the residual is the free swing&apos;s amplitude fitted over that hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Commissioned by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accepted by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time after the test move [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free swing: measured and fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured θ1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residuals (measured − fitted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limits changed in commissioning mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No limit or rating was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>— : not set (a crane unrated, a supervision off).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
