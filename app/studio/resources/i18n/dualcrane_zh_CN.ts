<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
    <context>
        <name>dualcrane::AnimationView</name>
        <message>
            <source>Back to the start</source>
            <translation>回到开始</translation>
        </message>
        <message>
            <source>Playback speed</source>
            <translation>播放速度</translation>
        </message>
        <message>
            <source>Overlay</source>
            <translation>叠加</translation>
        </message>
        <message>
            <source>Draw both runs in one view: shaped solid, unshaped as a ghost</source>
            <translation>在同一视图中绘制两次运行：整形后为实体，未整形为虚影</translation>
        </message>
        <message>
            <source>Pause</source>
            <translation>暂停</translation>
        </message>
        <message>
            <source>Play</source>
            <translation>播放</translation>
        </message>
        <message>
            <source>No valid crane geometry to draw</source>
            <translation>没有可绘制的有效吊车几何</translation>
        </message>
        <message>
            <source>At rest — no simulation yet</source>
            <translation>静止 — 尚无仿真</translation>
        </message>
        <message>
            <source>x [m]</source>
            <translation>x [m]</translation>
        </message>
        <message>
            <source>y [m]</source>
            <translation>y [m]</translation>
        </message>
        <message>
            <source>Shaped</source>
            <translation>整形后</translation>
        </message>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source> (ghost)</source>
            <translation>（虚影）</translation>
        </message>
        <message>
            <source>rope %1: %2 m (%3 m)</source>
            <translation>起升绳 %1：%2 m（%3 m）</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::CalibrationPage</name>
        <message>
            <source>Set the case&apos;s crane and design to the identified one: rope length, swing damping and the recommended shaper</source>
            <translation>将工况的起重机和设计设为辨识出的起重机：绳长、摆动阻尼和推荐的整形器</translation>
        </message>
        <message>
            <source>Apply is locked: %1.</source>
            <translation>应用已锁定：%1。</translation>
        </message>
        <message>
            <source>no calibration result yet</source>
            <translation>尚无标定结果</translation>
        </message>
        <message>
            <source>no shaper could be evaluated on the identified plant</source>
            <translation>无法在辨识出的对象上评估任何整形器</translation>
        </message>
        <message>
            <source>the case is locked while the drives are armed or moving: disarm first</source>
            <translation>驱动器使能或运动期间工况被锁定：请先解除使能</translation>
        </message>
        <message>
            <source>Applied to the case: %1.</source>
            <translation>已应用到工况：%1。</translation>
        </message>
        <message>
            <source>Calibration not applied: %1.</source>
            <translation>标定未应用：%1。</translation>
        </message>
        <message>
            <source>a calibration is in progress</source>
            <translation>标定正在进行</translation>
        </message>
        <message>
            <source>the drives must be armed (%1)</source>
            <translation>驱动器必须已使能（%1）</translation>
        </message>
        <message>
            <source>no valid case yet</source>
            <translation>尚无有效工况</translation>
        </message>
        <message>
            <source>trolley 1 has no swing sensor configured, so the swing cannot be measured (the built-in simulated drives and the shipped drivesim files have one)</source>
            <translation>小车 1 未配置摆角传感器，无法测量摆动（内置仿真驱动器和随附的 drivesim 文件都有）</translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation>已锁定：%1</translation>
        </message>
        <message>
            <source>Ready: the test move can run.</source>
            <translation>就绪：可以运行试验运动。</translation>
        </message>
        <message>
            <source>Not ready to calibrate: %1</source>
            <translation>无法标定：%1</translation>
        </message>
        <message>
            <source>Calibration: %1</source>
            <translation>标定：%1</translation>
        </message>
        <message>
            <source>not started: %1</source>
            <translation>未启动：%1</translation>
        </message>
        <message>
            <source>Choosing the test move…</source>
            <translation>正在选择试验运动…</translation>
        </message>
        <message>
            <source>no test move: %1</source>
            <translation>无试验运动：%1</translation>
        </message>
        <message>
            <source>not started: the drives are no longer armed</source>
            <translation>未启动：驱动器已不再使能</translation>
        </message>
        <message>
            <source>(no test move within the travel is predicted to leave %1°; the identification may refuse)</source>
            <translation>（行程内没有预计能留下 %1° 摆动的试验运动；辨识可能被拒绝）</translation>
        </message>
        <message>
            <source>the test move did not complete (%1): nothing identified</source>
            <translation>试验运动未完成（%1）：未辨识任何结果</translation>
        </message>
        <message>
            <source>the test move wrote no run log: nothing to identify</source>
            <translation>试验运动未写入运行日志：无可辨识内容</translation>
        </message>
        <message>
            <source>Identifying the swing and ranking the shapers…</source>
            <translation>正在辨识摆动并对整形器排序…</translation>
        </message>
        <message>
            <source>nothing identified: %1</source>
            <translation>未辨识：%1</translation>
        </message>
        <message>
            <source>Identified. Recommended: %1.</source>
            <translation>已辨识。推荐：%1。</translation>
        </message>
        <message>
            <source>Identified; no shaper meets the threshold.</source>
            <translation>已辨识；没有整形器满足阈值。</translation>
        </message>
        <message>
            <source>&lt;b&gt;Period&lt;/b&gt; %1 ± %2 s (natural %3 s; the case&apos;s model: %4 s)</source>
            <translation>&lt;b&gt;周期&lt;/b&gt; %1 ± %2 s（固有 %3 s；工况模型：%4 s）</translation>
        </message>
        <message>
            <source>&lt;b&gt;Damping&lt;/b&gt; ζ = %1 ± %2</source>
            <translation>&lt;b&gt;阻尼&lt;/b&gt; ζ = %1 ± %2</translation>
        </message>
        <message>
            <source>&lt;b&gt;Rope length&lt;/b&gt; %1 m explains it (the case: %2 m)</source>
            <translation>&lt;b&gt;绳长&lt;/b&gt; %1 m 可解释该周期（工况：%2 m）</translation>
        </message>
        <message>
            <source>Amplitude %1°, fit RMS %2°, %3 readings from %4 s to %5 s</source>
            <translation>幅值 %1°，拟合均方根 %2°，%3 个读数，%4 s 至 %5 s</translation>
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;: lag not identified (the run log has no reference columns)</source>
            <translation>&lt;b&gt;%1&lt;/b&gt;：未辨识滞后（运行日志没有给定值列）</translation>
        </message>
        <message>
            <source>%1: the test move did not excite the lag enough to identify it</source>
            <translation>%1：测试运动对滞后的激励不足，无法辨识</translation>
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;: speed lag %2 ms, dead time %3 ms (fit RMS %4 %); the drives file says %5 and %6 ms</source>
            <translation>&lt;b&gt;%1&lt;/b&gt;：速度滞后 %2 ms，死区时间 %3 ms（拟合均方根 %4 %）；驱动文件为 %5 和 %6 ms</translation>
        </message>
        <message>
            <source>set drives[%1].speed.speed_lag_ms = %2 and dead_time_ms = %3 in the drives file</source>
            <translation>请在驱动文件中设置 drives[%1].speed.speed_lag_ms = %2 和 dead_time_ms = %3</translation>
        </message>
        <message>
            <source>%1 ✔ recommended</source>
            <translation>%1 ✔ 推荐</translation>
        </message>
        <message>
            <source>Calibration: %1 Rope length %2 m explains the period %3 s.</source>
            <translation>标定：%1 绳长 %2 m 可解释周期 %3 s。</translation>
        </message>
        <message>
            <source>Apply to the case</source>
            <translation>应用到工况</translation>
        </message>
        <message>
            <source>Export CSV…</source>
            <translation>导出 CSV…</translation>
        </message>
        <message>
            <source>Export report…</source>
            <translation>导出报告…</translation>
        </message>
        <message>
            <source>The dated record of this calibration (JSON, and a PDF beside it): who and what, the test move, the fit, the shaper table, the recommendation and what Apply changed</source>
            <translation>本次标定的带日期记录（JSON，旁附 PDF）：人员与对象、测试移动、拟合、整形器表、推荐以及“应用”所作的更改</translation>
        </message>
        <message>
            <source>Save commissioning record…</source>
            <translation>保存调试记录…</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>Residual</source>
            <translation>残余</translation>
        </message>
        <message>
            <source>Worst over ± period</source>
            <translation>周期 ± 范围内最差</translation>
        </message>
        <message>
            <source>Delay</source>
            <translation>延迟</translation>
        </message>
        <message>
            <source>θ1 predicted by the case&apos;s model</source>
            <translation>工况模型预测的 θ1</translation>
        </message>
        <message>
            <source>θ1 measured</source>
            <translation>θ1 实测</translation>
        </message>
        <message>
            <source>θ1 fitted (free swing)</source>
            <translation>θ1 拟合（自由摆动）</translation>
        </message>
        <message>
            <source>time into the test move [s]</source>
            <translation>试验运动时间 [s]</translation>
        </message>
        <message>
            <source>θ1 swing [deg]</source>
            <translation>θ1 摆角 [deg]</translation>
        </message>
        <message>
            <source>There is no calibration result to export yet.</source>
            <translation>尚无可导出的标定结果。</translation>
        </message>
        <message>
            <source>Calibration report</source>
            <translation>标定报告</translation>
        </message>
        <message>
            <source>Case: rope length %1 m, trolley spacing %2 m, period %3 s</source>
            <translation>工况：绳长 %1 m，小车间距 %2 m，周期 %3 s</translation>
        </message>
        <message>
            <source>Test move: %1 m at %2 m/s, %3 m/s², then %4 s of free swing</source>
            <translation>试验运动：%1 m，%2 m/s，%3 m/s²，随后 %4 s 自由摆动</translation>
        </message>
        <message>
            <source>Identified: period %1 ± %2 s, damping %3 ± %4</source>
            <translation>辨识结果：周期 %1 ± %2 s，阻尼 %3 ± %4</translation>
        </message>
        <message>
            <source>Plant: rope length %1 m explains the natural period %2 s</source>
            <translation>对象：绳长 %1 m 可解释固有周期 %2 s</translation>
        </message>
        <message>
            <source>Export calibration CSV</source>
            <translation>导出标定 CSV</translation>
        </message>
        <message>
            <source>CSV files (*.csv)</source>
            <translation>CSV 文件 (*.csv)</translation>
        </message>
        <message>
            <source>Calibration CSV written: %1</source>
            <translation>标定 CSV 已写入：%1</translation>
        </message>
        <message>
            <source>Calibration CSV not written: %1</source>
            <translation>标定 CSV 未写入：%1</translation>
        </message>
        <message>
            <source>Export calibration report</source>
            <translation>导出标定报告</translation>
        </message>
        <message>
            <source>PDF document (*.pdf);;PNG image (*.png)</source>
            <translation>PDF 文档 (*.pdf);;PNG 图像 (*.png)</translation>
        </message>
        <message>
            <source>Calibration report written: %1</source>
            <translation>标定报告已写入：%1</translation>
        </message>
        <message>
            <source>no calibration to record</source>
            <translation>没有可记录的标定</translation>
        </message>
        <message>
            <source>Commissioning record not written: %1</source>
            <translation>调试记录未写入：%1</translation>
        </message>
        <message>
            <source>Commissioning record written: %1 (and its PDF)</source>
            <translation>调试记录已写入：%1（及其 PDF）</translation>
        </message>
        <message>
            <source>Commissioning record (*.json)</source>
            <translation>调试记录 (*.json)</translation>
        </message>
        <message>
            <source>Save commissioning record</source>
            <translation>保存调试记录</translation>
        </message>
        <message>
            <source>Calibration report not written: %1</source>
            <translation>标定报告未写入：%1</translation>
        </message>
        <message numerus="yes">
            <source>%n row(s) without an angle reading skipped</source>
            <translation>
                <numerusform>跳过了 %n 行没有摆角读数的数据</numerusform>
            </translation>
        </message>
        <message>
            <source>the fit leaves %1 times the sensor noise: another motion is mixed into the swing</source>
            <translation>拟合残差是传感器噪声的 %1 倍：摆动中混入了其他运动</translation>
        </message>
        <message>
            <source>the fitted and the zero-crossing periods differ by %1 %: the swing is not one damped oscillation (two modes, sensor spikes, a disturbance or the move inside the window)</source>
            <translation>拟合周期与过零周期相差 %1 %：摆动不是单一的阻尼振荡（两个模态、传感器尖峰、扰动或窗口内有运动）</translation>
        </message>
        <message>
            <source>the trolleys move inside the window (t = %1): the swing is not free there and its period is biased</source>
            <translation>小车在窗口内运动（t = %1）：此处摆动不是自由摆动，周期有偏差</translation>
        </message>
        <message>
            <source>No shaper could be evaluated on this plant.</source>
            <translation>在该对象上无法评估任何整形器。</translation>
        </message>
        <message>
            <source>%1: the shortest delay (%2) whose worst-case residual (%3) is within %4.</source>
            <translation>%1：最坏情况残余摆角（%3）不超过 %4 的整形器中延时最短（%2）。</translation>
        </message>
        <message>
            <source>No shaper keeps the worst case within %1; %2 leaves the least (%3): measure longer to narrow the period, or slow the move.</source>
            <translation>没有整形器能把最坏情况保持在 %1 以内；%2 残余最小（%3）：请延长测量以缩小周期范围，或放慢运动。</translation>
        </message>
        <message>
            <source>Plan test move</source>
            <translation>规划试验运动</translation>
        </message>
        <message>
            <source>Plans an unshaped test move as the next motion (Start in the Move panel runs it), then the free swing recorded and identified</source>
            <translation>将未整形的试验运动规划为下一个运动（由运动面板中的“开始运动”执行），随后记录并辨识自由摆动</translation>
        </message>
        <message>
            <source>Test move planned: unshaped trapezoid, %1 m at %2 m/s, %3 m/s²; then %4 s of free swing recorded. Review it in the Move panel and press Start.</source>
            <translation>试验运动已规划：未整形梯形，%1 m，%2 m/s，%3 m/s²；随后记录 %4 s 自由摆动。请在运动面板中查看，然后按“开始运动”。</translation>
        </message>
        <message>
            <source>Test move running: %1 m, then %2 s of free swing recorded…</source>
            <translation>试验运动进行中：%1 m，随后记录 %2 s 自由摆动…</translation>
        </message>
        <message>
            <source>The test move was not run: another motion was chosen.</source>
            <translation>试验运动未执行：已选择其他运动。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::ComparisonModel</name>
        <message>
            <source>Could not be simulated: %1</source>
            <translation>无法仿真：%1</translation>
        </message>
        <message>
            <source>A rope goes slack (tension ≤ 0).</source>
            <translation>有绳索松弛（张力 ≤ 0）。</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>θ1max
[°]</source>
            <translation>θ1max
[°]</translation>
        </message>
        <message>
            <source>θ1res
[°]</source>
            <translation>θ1res
[°]</translation>
        </message>
        <message>
            <source>θ3max
[°]</source>
            <translation>θ3max
[°]</translation>
        </message>
        <message>
            <source>Delay
[s]</source>
            <translation>延时
[s]</translation>
        </message>
        <message>
            <source>F min
[kN]</source>
            <translation>F 最小
[kN]</translation>
        </message>
        <message>
            <source>F max
[kN]</source>
            <translation>F 最大
[kN]</translation>
        </message>
        <message>
            <source>Largest |θ1 − θ1d| over the whole run.</source>
            <translation>整个运行过程中 |θ1 − θ1d| 的最大值。</translation>
        </message>
        <message>
            <source>Largest |θ1 − θ1d| once both trolleys have stopped (speed ≤ 1 mm/s).</source>
            <translation>两台小车都停止后（速度 ≤ 1 mm/s）|θ1 − θ1d| 的最大值。</translation>
        </message>
        <message>
            <source>Largest payload tilt |θ3| over the whole run.</source>
            <translation>整个运行过程中负载倾角 |θ3| 的最大值。</translation>
        </message>
        <message>
            <source>Time the shaper adds to the move: its last impulse time.</source>
            <translation>整形器给运动增加的时间：最后一个脉冲的时刻。</translation>
        </message>
        <message>
            <source>F min: the smallest hook load (rope tension) of either crane.</source>
            <translation>F 最小：两台吊车中最小的吊钩载荷（绳索张力）。</translation>
        </message>
        <message>
            <source>F max: the largest hook load (rope tension) of either crane.</source>
            <translation>F 最大：两台吊车中最大的吊钩载荷（绳索张力）。</translation>
        </message>
        <message>
            <source>The input shaper; the chosen one in bold. Double-click or press Enter on a row to use that shaper.</source>
            <translation>输入整形器；粗体为当前所选。双击某一行或按回车键即使用该整形器。</translation>
        </message>
        <message>
            <source>Not rated: give the cranes&apos; rated loads in the case&apos;s Ratings.</source>
            <translation>未设定额定载荷：请在工况的“额定值”中填写两台起重机的额定载荷。</translation>
        </message>
        <message>
            <source>Crane %1: peak hook load %2 kN ÷ (rated load %3 kN × derating %4) = %5 %</source>
            <translation>起重机 %1：吊钩载荷峰值 %2 kN ÷（额定载荷 %3 kN × 折减系数 %4）= %5 %</translation>
        </message>
        <message>
            <source>U1
[%]</source>
            <translation>U1
[%]</translation>
        </message>
        <message>
            <source>U2
[%]</source>
            <translation>U2
[%]</translation>
        </message>
        <message>
            <source>U%1: crane %1&apos;s utilisation, its largest hook load ÷ (rated load × tandem derating), as the lift plan gives it; above 100 % it exceeds its limit. Blank when the cranes are not rated.</source>
            <translation>U%1：起重机 %1 的利用率，即其最大吊钩载荷 ÷（额定载荷 × 双机抬吊折减系数），与吊装方案的算法相同；超过 100 % 即超出其限值。未设定额定载荷时为空。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DesignPanel</name>
        <message>
            <source>Damping ratio</source>
            <translation>阻尼比</translation>
        </message>
        <message>
            <source>Damping of the swing the shaper is designed for; 0 for ropes in air.</source>
            <translation>整形器设计所针对的摆动阻尼；空气中的绳索取 0。</translation>
        </message>
        <message>
            <source>Tolerable vibration</source>
            <translation>容许振动</translation>
        </message>
        <message>
            <source>Residual vibration the EI family accepts at the design frequency, in exchange for a wider insensitive band (the paper uses 10 %).</source>
            <translation>EI 类整形器在设计频率处容许的残余振动，以换取更宽的不敏感频带（论文取 10 %）。</translation>
        </message>
        <message>
            <source>&amp;Shaper</source>
            <translation>整形器(&amp;S)</translation>
        </message>
        <message>
            <source>&amp;Period model</source>
            <translation>周期模型(&amp;P)</translation>
        </message>
        <message>
            <source>Oscillation period (plant):</source>
            <translation>摆动周期（被控对象）：</translation>
        </message>
        <message>
            <source>Input shaper applied to both trolleys&apos; reference trajectory.</source>
            <translation>作用于两台小车参考轨迹的输入整形器。</translation>
        </message>
        <message>
            <source>Which period the shaper is designed for.</source>
            <translation>整形器按哪一个周期设计。</translation>
        </message>
        <message>
            <source>&amp;Design for nominal values that differ from the plant</source>
            <translation>按不同于被控对象的标称值设计(&amp;D)</translation>
        </message>
        <message>
            <source>Design the shaper for these crane values while simulating the plant above, to see how robust the shaper is to parameter errors (the paper&apos;s Table 2).</source>
            <translation>按这些吊车参数设计整形器，同时仿真上面的被控对象，以观察整形器对参数误差的鲁棒性（论文表 2）。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveAdapter</name>
        <message>
            <source>the jog and stop limits for the case&apos;s crane are still being computed; try again in a moment</source>
            <translation>工况吊车的点动和停车限值仍在计算中，请稍后再试</translation>
        </message>
        <message>
            <source>the drive settings changed while the plan was being checked</source>
            <translation>计划校核期间驱动器设置已更改</translation>
        </message>
        <message>
            <source>the plan cannot be checked: %1</source>
            <translation>计划无法校核：%1</translation>
        </message>
        <message>
            <source>Jog refused: %1</source>
            <translation>点动被拒绝：%1</translation>
        </message>
        <message>
            <source>Stop: shaped stop of both trolleys to rest, then latched.</source>
            <translation>停止：两台小车整形停止至静止，随后锁存。</translation>
        </message>
        <message>
            <source>Jog</source>
            <translation>点动</translation>
        </message>
        <message>
            <source>Disconnect the drives before changing their settings.</source>
            <translation>修改设置前请先断开驱动器。</translation>
        </message>
        <message>
            <source>Drive settings refused: %1</source>
            <translation>驱动器设置被拒绝：%1</translation>
        </message>
        <message>
            <source>Connecting both drives…</source>
            <translation>正在连接两台驱动器…</translation>
        </message>
        <message>
            <source>Arming both drives…</source>
            <translation>正在使能两台驱动器…</translation>
        </message>
        <message>
            <source>Stop: quick stop sent to both drives.</source>
            <translation>停止：已向两台驱动器发送快速停止。</translation>
        </message>
        <message>
            <source>E-STOP pressed by the operator: quick stop sent to both drives; arming is locked until Fault reset.</source>
            <translation>操作员按下急停：已向两台驱动器发送快速停止；在故障复位之前禁止使能。</translation>
        </message>
        <message>
            <source>%1: done.</source>
            <translation>%1：完成。</translation>
        </message>
        <message>
            <source>%1 refused: %2</source>
            <translation>%1 被拒绝：%2</translation>
        </message>
        <message>
            <source>Move completed: max tracking error %1 mm, max spacing error %2 mm, %3 cycles (%4 late).</source>
            <translation>运动完成：最大跟踪误差 %1 mm，最大间距误差 %2 mm，%3 个周期（%4 个延迟）。</translation>
        </message>
        <message>
            <source>Start refused by the limit check, nothing was sent:</source>
            <translation>启动被限值检查拒绝，未发送任何数据：</translation>
        </message>
        <message>
            <source>Move not completed (%1): %2</source>
            <translation>运动未完成（%1）：%2</translation>
        </message>
        <message>
            <source>Connect</source>
            <translation>连接</translation>
        </message>
        <message>
            <source>Disconnect</source>
            <translation>断开</translation>
        </message>
        <message>
            <source>Arm</source>
            <translation>使能</translation>
        </message>
        <message>
            <source>Disarm</source>
            <translation>解除使能</translation>
        </message>
        <message>
            <source>Start</source>
            <translation>启动</translation>
        </message>
        <message>
            <source>Stop</source>
            <translation>停止</translation>
        </message>
        <message>
            <source>E-STOP</source>
            <translation>急停</translation>
        </message>
        <message>
            <source>Fault reset</source>
            <translation>故障复位</translation>
        </message>
        <message>
            <source>New drive settings: %1 is carried over; fault reset after connecting.</source>
            <translation>新的驱动器设置：%1 被保留；连接后请进行故障复位。</translation>
        </message>
        <message>
            <source>Arm refused: %1</source>
            <translation>使能被拒绝：%1</translation>
        </message>
        <message>
            <source>Disarming both drives (no quick stop)…</source>
            <translation>正在解除两台驱动器的使能（不快速停止）…</translation>
        </message>
        <message>
            <source>no drives connected</source>
            <translation>未连接驱动器</translation>
        </message>
        <message>
            <source>Start refused: %1</source>
            <translation>启动被拒绝：%1</translation>
        </message>
        <message>
            <source>Run log: %1 (kept as %2 when the move ends)</source>
            <translation>运行日志：%1（运动结束后保存为 %2）</translation>
        </message>
        <message>
            <source>Stop: nothing connected, nothing to stop.</source>
            <translation>停止：未连接任何设备，无需停止。</translation>
        </message>
        <message>
            <source>E-STOP pressed: the drive settings are invalid, so nothing is connected and nothing can move.</source>
            <translation>已按下急停：驱动器设置无效，因此未连接任何设备，也没有任何设备可以运动。</translation>
        </message>
        <message>
            <source>E-STOP pressed: nothing is connected, so nothing was moving. The stop is latched: after connecting, Fault reset before arming.</source>
            <translation>已按下急停：未连接任何设备，因此没有设备在运动。停止已锁存：连接后须先故障复位才能使能。</translation>
        </message>
        <message>
            <source>E-STOP pressed: connecting cancelled; the stop is latched until Fault reset.</source>
            <translation>已按下急停：连接已取消；停止锁存至故障复位。</translation>
        </message>
        <message>
            <source>trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>E-STOP pressed by the operator: quick stop sent; %1 does not answer (its link is down), its own watchdog has to stop it. Arming is locked until Fault reset.</source>
            <translation>操作员按下急停：已发送快速停止；%1 无应答（链路中断），只能由其自身的看门狗停止。在故障复位之前禁止使能。</translation>
        </message>
        <message>
            <source>E-STOP pressed by the operator: neither drive answers (links down); only their own watchdogs can stop them. Arming is locked until Fault reset.</source>
            <translation>操作员按下急停：两台驱动器均无应答（链路中断）；只能由其自身的看门狗停止。在故障复位之前禁止使能。</translation>
        </message>
        <message>
            <source>Fault reset of both drives…</source>
            <translation>正在对两台驱动器进行故障复位…</translation>
        </message>
        <message>
            <source>Run log written: %1</source>
            <translation>运行日志已写入：%1</translation>
        </message>
        <message>
            <source>Run log kept: %1</source>
            <translation>运行日志已保存：%1</translation>
        </message>
        <message>
            <source>New simulated rig for the new settings: trolley 1 at %1 m, trolley 2 at %2 m.</source>
            <translation>按新设置建立新的仿真设备：小车 1 位于 %1 m，小车 2 位于 %2 m。</translation>
        </message>
        <message>
            <source>No fault injected: %1 is not a connected simulated drive.</source>
            <translation>未注入故障：%1 不是已连接的仿真驱动器。</translation>
        </message>
        <message>
            <source>Simulator: fault 0x%1 injected on %2.</source>
            <translation>仿真器：已在 %2 上注入故障 0x%1。</translation>
        </message>
        <message>
            <source>Simulator: %1&apos;s link dropped (it stops answering).</source>
            <translation>仿真器：%1 的链路已断开（不再应答）。</translation>
        </message>
        <message>
            <source>Simulator: %1 stalled (blocked, no fault raised).</source>
            <translation>仿真器：%1 已堵转（被卡住，未报故障）。</translation>
        </message>
        <message>
            <source>Refused: %1 is not a connected simulated drive.</source>
            <translation>已拒绝：%1 不是已连接的仿真驱动器。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveConsole</name>
        <message>
            <source>Hold:</source>
            <translation>保持：</translation>
        </message>
        <message>
            <source>Peak θ1</source>
            <translation>最大摆角 θ1</translation>
        </message>
        <message>
            <source>Residual (no hold)</source>
            <translation>残余摆动（无保持）</translation>
        </message>
        <message>
            <source>Residual</source>
            <translation>残余摆动</translation>
        </message>
        <message>
            <source>Residual over %1 s</source>
            <translation>残余摆动（%1 s 内）</translation>
        </message>
        <message>
            <source>Hook %1</source>
            <translation>吊钩 %1</translation>
        </message>
        <message>
            <source>Hook %1 ≤ %2</source>
            <translation>吊钩 %1 ≤ %2</translation>
        </message>
        <message>
            <source>Runs</source>
            <translation>运行记录</translation>
        </message>
        <message>
            <source>The run logs with their date, case, shaper and measured residual; open one to replay it against the model</source>
            <translation>运行日志及其日期、工况、整形器和实测残余摆动；打开一份即可按模型回放</translation>
        </message>
        <message>
            <source>Run record not written: %1</source>
            <translation>运行记录未写入：%1</translation>
        </message>
        <message>
            <source>After each motion both trolleys stand still under control this long, the swing recorded: the residual swing is fitted over it (half a swing period at least; a few periods for a figure to trust)</source>
            <translation>每次运动后两台小车在控制下静止保持这段时间并记录摆动：残余摆动在此期间拟合（至少半个摆动周期；要得到可信的数值需几个周期）</translation>
        </message>
        <message>
            <source>measured</source>
            <translation>实测</translation>
        </message>
        <message>
            <source>predicted</source>
            <translation>预测</translation>
        </message>
        <message>
            <source>Jog</source>
            <translation>点动</translation>
        </message>
        <message>
            <source>Limit check: checking… (limits, predicted hook loads). Start is locked until the verdict is in.</source>
            <translation>限值校核：校核中…（限值、预测吊钩载荷）。结论得出前启动被锁定。</translation>
        </message>
        <message>
            <source>the plan&apos;s check is still running</source>
            <translation>计划校核仍在进行</translation>
        </message>
        <message>
            <source>The drive settings and the simulated plant are locked while the drives are connected: Disconnect to change them.</source>
            <translation>驱动器连接期间，驱动器设置和仿真对象均已锁定：请先断开再更改。</translation>
        </message>
        <message>
            <source>The drive settings are refused: %1</source>
            <translation>驱动器设置被拒绝：%1</translation>
        </message>
        <message>
            <source>Jog refused: %1.</source>
            <translation>点动被拒绝：%1。</translation>
        </message>
        <message>
            <source>Jogs and stops stay unshaped: %1</source>
            <translation>点动和停止保持未整形：%1</translation>
        </message>
        <message>
            <source>Stop both trolleys: during a move or a jog a shaped stop to rest (the load comes to rest with them), otherwise a quick stop; latches until Fault reset when the drives were armed</source>
            <translation>停止两台小车：运动或点动中为整形停止至静止（负载随之静止），否则为快速停止；驱动器已使能时锁存，直至故障复位</translation>
        </message>
        <message>
            <source>Jogging: both trolleys follow the jog command.</source>
            <translation>点动中：两台小车跟随点动指令。</translation>
        </message>
        <message>
            <source>Shaped stop: both trolleys coming to rest…</source>
            <translation>整形停止：两台小车正在停稳…</translation>
        </message>
        <message>
            <source>t = %1 s, jog command %2 %</source>
            <translation>t = %1 s，点动指令 %2 %</translation>
        </message>
        <message>
            <source>Event log</source>
            <translation>事件日志</translation>
        </message>
        <message>
            <source>STOPPED (%1): %2</source>
            <translation>已停止（%1）：%2</translation>
        </message>
        <message>
            <source>Load drives file</source>
            <translation>加载驱动器文件</translation>
        </message>
        <message>
            <source>Drives files (*.json)</source>
            <translation>驱动器文件 (*.json)</translation>
        </message>
        <message>
            <source>Drives file not loaded: %1</source>
            <translation>驱动器文件未加载：%1</translation>
        </message>
        <message>
            <source>Drives file loaded: %1</source>
            <translation>驱动器文件已加载：%1</translation>
        </message>
        <message>
            <source>Save drives file</source>
            <translation>保存驱动器文件</translation>
        </message>
        <message>
            <source>Drives file saved: %1</source>
            <translation>驱动器文件已保存：%1</translation>
        </message>
        <message>
            <source>Drives file not saved: %1</source>
            <translation>驱动器文件未保存：%1</translation>
        </message>
        <message>
            <source>Move</source>
            <translation>运动</translation>
        </message>
        <message>
            <source>Connect</source>
            <translation>连接</translation>
        </message>
        <message>
            <source>Disconnect</source>
            <translation>断开</translation>
        </message>
        <message>
            <source>Arm</source>
            <translation>使能</translation>
        </message>
        <message>
            <source>Start move</source>
            <translation>开始运动</translation>
        </message>
        <message>
            <source>Stop</source>
            <translation>停止</translation>
        </message>
        <message>
            <source>Fault reset</source>
            <translation>故障复位</translation>
        </message>
        <message>
            <source>Simulator faults (simulated drives, while connected)</source>
            <translation>仿真器故障（仅仿真驱动器，连接时）</translation>
        </message>
        <message>
            <source>CiA 402 error code the drive reports (0x2310 continuous over-current)</source>
            <translation>驱动器报告的 CiA 402 错误码（0x2310 持续过流）</translation>
        </message>
        <message>
            <source>Fault code</source>
            <translation>故障码</translation>
        </message>
        <message>
            <source>Trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>x%1 commanded</source>
            <translation>x%1 指令</translation>
        </message>
        <message>
            <source>x%1 actual</source>
            <translation>x%1 实际</translation>
        </message>
        <message>
            <source>spacing error</source>
            <translation>间距误差</translation>
        </message>
        <message>
            <source>time into the move [s]</source>
            <translation>运动开始后的时间 [s]</translation>
        </message>
        <message>
            <source>trolley position [m]</source>
            <translation>小车位置 [m]</translation>
        </message>
        <message>
            <source>spacing error [mm]</source>
            <translation>间距误差 [mm]</translation>
        </message>
        <message>
            <source>Disconnect the drives before changing their settings.</source>
            <translation>修改设置前请先断开驱动器。</translation>
        </message>
        <message>
            <source>No plan yet: a valid preview provides one.</source>
            <translation>尚无运动计划：有效的预览会生成一个。</translation>
        </message>
        <message>
            <source>The plan cannot be checked: %1</source>
            <translation>无法检查运动计划：%1</translation>
        </message>
        <message>
            <source>x1 %1 → %2 m, x2 %3 → %4 m, %5 s</source>
            <translation>x1 %1 → %2 m，x2 %3 → %4 m，%5 s</translation>
        </message>
        <message>
            <source>Limit check: not possible. %1</source>
            <translation>限值检查：无法进行。%1</translation>
        </message>
        <message>
            <source>Limit check: passed. Every setpoint is within travel, speed and acceleration limits.</source>
            <translation>限值检查：通过。所有设定点均在行程、速度和加速度限值之内。</translation>
        </message>
        <message numerus="yes">
            <source>Limit check: REFUSED, %n violation(s). Start is locked.</source>
            <translation>
                <numerusform>限值检查：拒绝，%n 处违规。启动已锁定。</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>the plan fails its limit check (%n violation(s))</source>
            <translation>
                <numerusform>运动计划未通过限值检查（%n 处违规）</numerusform>
            </translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation>已锁定：%1</translation>
        </message>
        <message>
            <source>Not connected</source>
            <translation>未连接</translation>
        </message>
        <message>
            <source>%1 drive</source>
            <translation>%1 驱动器</translation>
        </message>
        <message>
            <source>LINK DOWN</source>
            <translation>链路中断</translation>
        </message>
        <message>
            <source>Fault 0x%1</source>
            <translation>故障 0x%1</translation>
        </message>
        <message>
            <source>status word %1</source>
            <translation>状态字 %1</translation>
        </message>
        <message>
            <source>actual %1 m, commanded %2 m</source>
            <translation>实际 %1 m，指令 %2 m</translation>
        </message>
        <message>
            <source>missed replies: %1</source>
            <translation>未应答次数：%1</translation>
        </message>
        <message>
            <source>t = %1 / %2 s</source>
            <translation>t = %1 / %2 s</translation>
        </message>
        <message>
            <source>spacing error %1 mm (max %2)</source>
            <translation>间距误差 %1 mm（最大 %2）</translation>
        </message>
        <message>
            <source>Connect refused: %1</source>
            <translation>连接被拒绝：%1</translation>
        </message>
        <message>
            <source>Start refused: %1.</source>
            <translation>启动被拒绝：%1。</translation>
        </message>
        <message>
            <source>Save event log…</source>
            <translation>保存事件日志…</translation>
        </message>
        <message>
            <source>Write the whole event log to a text file</source>
            <translation>将完整的事件日志写入文本文件</translation>
        </message>
        <message>
            <source>Disarm</source>
            <translation>解除使能</translation>
        </message>
        <message>
            <source>Both drives back to ready to switch on, without a quick stop (nothing is latched)</source>
            <translation>两台驱动器回到“准备接通”状态，不快速停止（不锁存任何停止）</translation>
        </message>
        <message>
            <source>Clears a latched stop: both drives through fault reset, confirmed by their status words</source>
            <translation>清除已锁存的停止：两台驱动器执行故障复位，并由其状态字确认</translation>
        </message>
        <message>
            <source>Inject fault</source>
            <translation>注入故障</translation>
        </message>
        <message>
            <source>Drop link</source>
            <translation>断开链路</translation>
        </message>
        <message>
            <source>Stall</source>
            <translation>堵转</translation>
        </message>
        <message>
            <source>Controller</source>
            <translation>控制器</translation>
        </message>
        <message>
            <source>the preview predicts a slack rope (a hook load falls to %1 kN)</source>
            <translation>预览预测会出现松绳（吊钩载荷降至 %1 kN）</translation>
        </message>
        <message>
            <source>Predicted swing and hook loads: no preview yet.</source>
            <translation>预测摆动与吊钩载荷：尚无预览。</translation>
        </message>
        <message>
            <source>θ1max %1, residual %2, hook load %3 … %4 kN</source>
            <translation>θ1max %1，残余 %2，吊钩载荷 %3 … %4 kN</translation>
        </message>
        <message>
            <source>Load check (%1): REFUSED, predicted slack rope. %2. Start is locked.</source>
            <translation>载荷检查（%1）：拒绝，预测会出现松绳。%2。启动已锁定。</translation>
        </message>
        <message>
            <source>Load check (%1): passed, no slack rope. %2.</source>
            <translation>载荷检查（%1）：通过，无松绳。%2。</translation>
        </message>
        <message>
            <source>Arming both drives…</source>
            <translation>正在使能两台驱动器…</translation>
        </message>
        <message>
            <source>Moving: the drives follow the plan shown.</source>
            <translation>运动中：驱动器按所示计划运行。</translation>
        </message>
        <message>
            <source>Stopping both trolleys…</source>
            <translation>正在停止两台小车…</translation>
        </message>
        <message>
            <source>Ready to start</source>
            <translation>可以启动</translation>
        </message>
        <message>
            <source>Not ready to start: %1</source>
            <translation>无法启动：%1</translation>
        </message>
        <message>
            <source>Ready to arm</source>
            <translation>可以使能</translation>
        </message>
        <message>
            <source>Not ready to arm: %1</source>
            <translation>无法使能：%1</translation>
        </message>
        <message>
            <source>%1 of %2 cycles of this move ran late</source>
            <translation>本次运动 %2 个周期中有 %1 个延迟</translation>
        </message>
        <message>
            <source>the latest cycle woke %1 ms late</source>
            <translation>最近一个周期延迟了 %1 ms</translation>
        </message>
        <message>
            <source>⚠ Controller cycles late: %1. A drive quick-stops itself when no setpoint arrives for %2 ms (its watchdog).</source>
            <translation>⚠ 控制器周期延迟：%1。驱动器在 %2 ms 内收不到设定点时会自行快速停止（其看门狗）。</translation>
        </message>
        <message>
            <source>Enable both drives; they hold where they stand</source>
            <translation>使能两台驱动器；小车保持在当前位置</translation>
        </message>
        <message>
            <source>%1 mm</source>
            <translation>%1 mm</translation>
        </message>
        <message>
            <source>tracking error %1, speed %2 m/s</source>
            <translation>跟踪误差 %1，速度 %2 m/s</translation>
        </message>
        <message>
            <source>status word %1, bits %2</source>
            <translation>状态字 %1，置位 %2</translation>
        </message>
        <message>
            <source>tracking error %1, speed %2 m/s (reference %3 m/s)</source>
            <translation>跟踪误差 %1，速度 %2 m/s（给定 %3 m/s）</translation>
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt;</source>
            <translation>&lt;b&gt;%1&lt;/b&gt;</translation>
        </message>
        <message>
            <source>E-STOP</source>
            <translation>急停</translation>
        </message>
        <message>
            <source>spacing error —</source>
            <translation>间距误差 —</translation>
        </message>
        <message>
            <source>Stop reason: %1. %2</source>
            <translation>停止原因：%1。%2</translation>
        </message>
        <message>
            <source>Warning: %1 controller cycles late so far in this move (latest %2 ms late). Late cycles delay setpoints; a drive&apos;s watchdog stops it when they stay away too long.</source>
            <translation>警告：本次运动至今已有 %1 个控制器周期延迟（最近一次延迟 %2 ms）。周期延迟会推迟设定点；设定点中断过久时驱动器的看门狗会使其停止。</translation>
        </message>
        <message>
            <source>Save event log</source>
            <translation>保存事件日志</translation>
        </message>
        <message>
            <source>Text files (*.txt);;All files (*)</source>
            <translation>文本文件 (*.txt);;所有文件 (*)</translation>
        </message>
        <message>
            <source>Event log saved: %1</source>
            <translation>事件日志已保存：%1</translation>
        </message>
        <message>
            <source>Event log not saved: %1</source>
            <translation>事件日志未保存：%1</translation>
        </message>
        <message>
            <source>Arm refused: %1.</source>
            <translation>使能被拒绝：%1。</translation>
        </message>
        <message>
            <source>Quick stop of both trolleys (a controlled stop, category 2: they decelerate and hold); latches until Fault reset when the drives were armed</source>
            <translation>两台小车快速停止（受控停止，类别 2：减速并保持）；若驱动器已使能，则锁存至故障复位</translation>
        </message>
        <message>
            <source>stop</source>
            <translation>停止</translation>
        </message>
        <message>
            <source>Clear the latched stop (%1) of both drives? Arming is possible again afterwards: make sure the cause is gone and nobody is under the load.</source>
            <translation>清除两台驱动器已锁存的停止（%1）？清除后即可再次使能：请确认原因已排除且负载下方无人。</translation>
        </message>
        <message>
            <source>&amp;Other drives file…</source>
            <translation>其他驱动器文件(&amp;O)…</translation>
        </message>
        <message>
            <source>&lt;b&gt;%1 latched&lt;/b&gt;: Fault reset to go on</source>
            <translation>&lt;b&gt;%1 已锁存&lt;/b&gt;：故障复位后才能继续</translation>
        </message>
        <message>
            <source>Rope length [m]</source>
            <translation>绳长 [m]</translation>
        </message>
        <message>
            <source>Spacing offset [m]</source>
            <translation>间距偏差 [m]</translation>
        </message>
        <message>
            <source>Swing damping ζ</source>
            <translation>摆动阻尼 ζ</translation>
        </message>
        <message>
            <source>Sensor noise σ [deg]</source>
            <translation>传感器噪声 σ [deg]</translation>
        </message>
        <message>
            <source>Sensor bias [deg]</source>
            <translation>传感器偏置 [deg]</translation>
        </message>
        <message>
            <source>θ1 predicted</source>
            <translation>θ1 预测</translation>
        </message>
        <message>
            <source>θ1 measured</source>
            <translation>θ1 实测</translation>
        </message>
        <message>
            <source>θ1 swing [deg]</source>
            <translation>θ1 摆角 [deg]</translation>
        </message>
        <message>
            <source>Live plot</source>
            <translation>实时曲线</translation>
        </message>
        <message>
            <source>Calibrate</source>
            <translation>标定</translation>
        </message>
        <message>
            <source>Commissioning: a test move, the free swing identified, every shaper ranked on the crane as it is</source>
            <translation>调试：一次试验运动，辨识自由摆动，在实际起重机上对每个整形器排序</translation>
        </message>
        <message>
            <source>Connect refused: the simulated plant: %1</source>
            <translation>连接被拒绝：仿真对象：%1</translation>
        </message>
        <message>
            <source>Simulated plant (applied at the next connect)</source>
            <translation>仿真对象（下次连接时生效）</translation>
        </message>
        <message>
            <source>Plant differs from the case</source>
            <translation>对象与工况不同</translation>
        </message>
        <message>
            <source>The built-in simulated crane as it really is, unlike the case (as dualcrane-drivesim&apos;s --set, --swing-damping, --sensor-noise-deg and --sensor-bias-deg): what a calibration should find</source>
            <translation>内置仿真起重机的真实参数，与工况不同（相当于 dualcrane-drivesim 的 --set、--swing-damping、--sensor-noise-deg 和 --sensor-bias-deg）：标定应当找出的结果</translation>
        </message>
        <message>
            <source>%1 cannot be planned: %2</source>
            <translation>无法规划%1：%2</translation>
        </message>
        <message>
            <source>Calibration test move</source>
            <translation>标定试验运动</translation>
        </message>
        <message>
            <source>Case move</source>
            <translation>工况运动</translation>
        </message>
        <message>
            <source>Go to target</source>
            <translation>前往目标</translation>
        </message>
        <message>
            <source>Go to x1 = %1 m</source>
            <translation>前往 x1 = %1 m</translation>
        </message>
        <message>
            <source>Measured swing %1° (rest angle removed); hook loads %2 kN, %3 kN.</source>
            <translation>实测摆角 %1°（已去除静止角）；吊钩载荷 %2 kN，%3 kN。</translation>
        </message>
        <message>
            <source>Ropes measured %1 m, %2 m.</source>
            <translation>实测绳长 %1 m、%2 m。</translation>
        </message>
        <message>
            <source>Measured swing: no swing sensor.</source>
            <translation>实测摆角：无摆角传感器。</translation>
        </message>
        <message>
            <source>Measured swing: watching…</source>
            <translation>实测摆角：观测中…</translation>
        </message>
        <message>
            <source>Next motion: %1</source>
            <translation>下一个运动：%1</translation>
        </message>
        <message>
            <source>Next: %1 — %2</source>
            <translation>下一个：%1 — %2</translation>
        </message>
        <message>
            <source>Next: %1 — no plan</source>
            <translation>下一个：%1 — 无计划</translation>
        </message>
        <message>
            <source>Over the start limit %1°: settle the load before the next motion.</source>
            <translation>超过启动限值 %1°：请在下一个运动前先消摆。</translation>
        </message>
        <message>
            <source>Plan case move</source>
            <translation>规划工况运动</translation>
        </message>
        <message>
            <source>Plan settle</source>
            <translation>规划消摆</translation>
        </message>
        <message>
            <source>Predicted swing and hook loads: computing…</source>
            <translation>预测摆角和吊钩载荷：计算中…</translation>
        </message>
        <message>
            <source>Predicted: not possible (%1).</source>
            <translation>预测：无法进行（%1）。</translation>
        </message>
        <message>
            <source>Predicted: θ1 up to %1°; hook load crane 1 %2 … %3 kN, crane 2 %4 … %5 kN.</source>
            <translation>预测：θ1 最大 %1°；吊钩载荷 起重机 1 %2 … %3 kN，起重机 2 %4 … %5 kN。</translation>
        </message>
        <message>
            <source>Return to start</source>
            <translation>返回起点</translation>
        </message>
        <message>
            <source>Return to start x1 = %1 m</source>
            <translation>返回起点 x1 = %1 m</translation>
        </message>
        <message>
            <source>Send the plan shown (%1) to both drives</source>
            <translation>将所示计划（%1）发送到两台驱动器</translation>
        </message>
        <message>
            <source>Settle</source>
            <translation>消摆</translation>
        </message>
        <message>
            <source>Settle re-timed to the latest swing readings; checked again before it is sent.</source>
            <translation>消摆已按最新摆角读数重新定时；发送前再次检查。</translation>
        </message>
        <message>
            <source>Settle refused: %1.</source>
            <translation>消摆被拒绝：%1。</translation>
        </message>
        <message>
            <source>Start: %1 — %2</source>
            <translation>启动：%1 — %2</translation>
        </message>
        <message>
            <source>The case&apos;s move as the next motion again, instead of the one chosen</source>
            <translation>重新以工况运动作为下一个运动，取代所选运动</translation>
        </message>
        <message>
            <source>The load swings more than a start allows: plan a settle move that cancels it as the next motion</source>
            <translation>负载摆动超过启动允许值：规划一个抵消摆动的消摆运动作为下一个运动</translation>
        </message>
        <message>
            <source>the settle cannot be planned: %1</source>
            <translation>无法规划消摆：%1</translation>
        </message>
        <message>
            <source>Speeds</source>
            <translation>速度</translation>
        </message>
        <message>
            <source>Each converter&apos;s speed reference, as the controller sends it (dashed), beside the speed it reports (solid)</source>
            <translation>各变频器的速度给定（控制器发送值，虚线）与其反馈速度（实线）对照</translation>
        </message>
        <message>
            <source>Hoist %1</source>
            <translation>起升 %1</translation>
        </message>
        <message>
            <source>rope %1 m; hoist at %2 m, commanded %3 m</source>
            <translation>绳长 %1 m；起升位置 %2 m，指令 %3 m</translation>
        </message>
        <message>
            <source>%1: </source>
            <translation>%1：</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveNames</name>
        <message>
            <source>Not ready to switch on</source>
            <translation>未准备好接通</translation>
        </message>
        <message>
            <source>Switch on disabled</source>
            <translation>禁止接通</translation>
        </message>
        <message>
            <source>Ready to switch on</source>
            <translation>准备接通</translation>
        </message>
        <message>
            <source>Switched on</source>
            <translation>已接通</translation>
        </message>
        <message>
            <source>Operation enabled</source>
            <translation>运行已使能</translation>
        </message>
        <message>
            <source>Quick stop active</source>
            <translation>快速停止激活</translation>
        </message>
        <message>
            <source>Fault reaction active</source>
            <translation>故障响应激活</translation>
        </message>
        <message>
            <source>Fault</source>
            <translation>故障</translation>
        </message>
        <message>
            <source>Unknown state</source>
            <translation>未知状态</translation>
        </message>
        <message>
            <source>disconnected</source>
            <translation>未连接</translation>
        </message>
        <message>
            <source>connecting</source>
            <translation>连接中</translation>
        </message>
        <message>
            <source>connected</source>
            <translation>已连接</translation>
        </message>
        <message>
            <source>arming</source>
            <translation>使能中</translation>
        </message>
        <message>
            <source>armed</source>
            <translation>已使能</translation>
        </message>
        <message>
            <source>running</source>
            <translation>运动中</translation>
        </message>
        <message>
            <source>stopping</source>
            <translation>停止中</translation>
        </message>
        <message>
            <source>stopped</source>
            <translation>已停止</translation>
        </message>
        <message>
            <source>none</source>
            <translation>无</translation>
        </message>
        <message>
            <source>operator stop</source>
            <translation>操作员停止</translation>
        </message>
        <message>
            <source>E-STOP</source>
            <translation>急停</translation>
        </message>
        <message>
            <source>drive fault</source>
            <translation>驱动器故障</translation>
        </message>
        <message>
            <source>drive left operation</source>
            <translation>驱动器退出运行</translation>
        </message>
        <message>
            <source>reply timeout</source>
            <translation>应答超时</translation>
        </message>
        <message>
            <source>link lost</source>
            <translation>链路丢失</translation>
        </message>
        <message>
            <source>tracking error</source>
            <translation>跟踪误差</translation>
        </message>
        <message>
            <source>spacing error</source>
            <translation>间距误差</translation>
        </message>
        <message>
            <source>stop timeout</source>
            <translation>停止超时</translation>
        </message>
        <message>
            <source>settle timeout</source>
            <translation>稳定超时</translation>
        </message>
        <message>
            <source>run log failed</source>
            <translation>运行日志写入失败</translation>
        </message>
        <message>
            <source>another master</source>
            <translation>另一主站</translation>
        </message>
        <message>
            <source>internal</source>
            <translation>内部错误</translation>
        </message>
        <message>
            <source>nothing connected</source>
            <translation>未连接任何设备</translation>
        </message>
        <message>
            <source>stop latched: fault reset first</source>
            <translation>停止已锁存：请先故障复位</translation>
        </message>
        <message>
            <source>not connected</source>
            <translation>未连接</translation>
        </message>
        <message>
            <source>not while running; stop first</source>
            <translation>运动中不可；请先停止</translation>
        </message>
        <message>
            <source>not armed</source>
            <translation>未使能</translation>
        </message>
        <message>
            <source>not armed; arm first</source>
            <translation>未使能；请先使能</translation>
        </message>
        <message>
            <source>not connected: the reset needs both drives to answer</source>
            <translation>未连接：复位需要两台驱动器都应答</translation>
        </message>
        <message>
            <source>not while %1; stop or disarm first</source>
            <translation>%1时不可；请先停止或解除使能</translation>
        </message>
        <message>
            <source>not while %1</source>
            <translation>%1时不可</translation>
        </message>
        <message>
            <source>swing limit</source>
            <translation>摆角限值</translation>
        </message>
        <message>
            <source>jog timeout</source>
            <translation>点动超时</translation>
        </message>
        <message>
            <source>hook overload</source>
            <translation>吊钩超载</translation>
        </message>
        <message>
            <source>rope length changed</source>
            <translation>绳长已变</translation>
        </message>
        <message>
            <source>tilt limit</source>
            <translation>倾斜超限</translation>
        </message>
        <message>
            <source>Both trolleys</source>
            <translation>两台小车</translation>
        </message>
        <message>
            <source>Trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>%1: position %2 at t = %3 is beyond the travel maximum %4</source>
            <translation>%1：t = %3 时位置 %2 超出行程上限 %4</translation>
        </message>
        <message>
            <source>%1: position %2 at t = %3 is below the travel minimum %4</source>
            <translation>%1：t = %3 时位置 %2 低于行程下限 %4</translation>
        </message>
        <message>
            <source>%1: speed %2 at t = %3 exceeds the maximum %4</source>
            <translation>%1：t = %3 时速度 %2 超过最大值 %4</translation>
        </message>
        <message>
            <source>%1: acceleration %2 at t = %3 exceeds the maximum %4</source>
            <translation>%1：t = %3 时加速度 %2 超过最大值 %4</translation>
        </message>
        <message>
            <source>%1: the trolley stands %2 from where the plan starts (allowed: within %3)</source>
            <translation>%1：小车距计划起点 %2（允许：%3 以内）</translation>
        </message>
        <message>
            <source>The start spacing differs from D by %1 (allowed: within %2)</source>
            <translation>起始间距与 D 相差 %1（允许：%2 以内）</translation>
        </message>
        <message>
            <source>The commanded spacing x2 − x1 = %1 at t = %2: the trolleys would collide</source>
            <translation>t = %2 时指令间距 x2 − x1 = %1：两台小车会相撞</translation>
        </message>
        <message>
            <source>%1: the plan cannot be run at t = %2 (no trajectory, not finite, or a hold or duration out of range)</source>
            <translation>%1：计划在 t = %2 无法执行（没有轨迹、数值无穷，或保持时间、时长超出范围）</translation>
        </message>
        <message>
            <source>INFO</source>
            <comment>event log tag</comment>
            <translation>信息</translation>
        </message>
        <message>
            <source>WARNING</source>
            <comment>event log tag</comment>
            <translation>警告</translation>
        </message>
        <message>
            <source>FAULT</source>
            <comment>event log tag</comment>
            <translation>故障</translation>
        </message>
        <message>
            <source>STOP</source>
            <comment>event log tag</comment>
            <translation>停止</translation>
        </message>
        <message>
            <source>STATE</source>
            <comment>event log tag</comment>
            <translation>状态</translation>
        </message>
        <message>
            <source>COMPLETED</source>
            <comment>event log tag</comment>
            <translation>完成</translation>
        </message>
        <message>
            <source>Crane %1</source>
            <translation>起重机 %1</translation>
        </message>
        <message>
            <source>%1: predicted hook load %2 at t = %3 exceeds its limit %4 (rated load × derating)</source>
            <translation>%1：预测吊钩载荷 %2（t = %3）超过其限值 %4（额定载荷 × 折减系数）</translation>
        </message>
        <message>
            <source>%1: predicted slack rope, the hook load falls to %2 at t = %3 (a gentler move or a shaper keeps it taut)</source>
            <translation>%1：预测钢丝绳松弛，吊钩载荷在 t = %3 降至 %2（更平缓的运动或整形器可使绳索保持张紧）</translation>
        </message>
        <message>
            <source>%1: the plan does not end at standstill (%2 at its end)</source>
            <translation>%1：计划结束时未静止（结束时 %2）</translation>
        </message>
        <message>
            <source>The model cannot predict this plan&apos;s hook loads, so it does not run</source>
            <translation>模型无法预测该计划的吊钩载荷，因此不执行</translation>
        </message>
        <message>
            <source>%1: the load swings %2 about its rest angle (allowed: %3): settle it first</source>
            <translation>%1：负载绕其静止角摆动 %2（允许：%3）：请先消摆</translation>
        </message>
        <message>
            <source>The case hoists during the move, and no hoist is driven here: hoist before or after the move</source>
            <translation>该工况在移动中起升，而此处不驱动起升机构：请在移动之前或之后起升</translation>
        </message>
        <message>
            <source>The payload tilts %1 on the measured ropes (allowed: %2): level it with the hoists first</source>
            <translation>按实测绳长负载倾斜 %1（允许：%2）：请先用起升机构调平</translation>
        </message>
        <message>
            <source>Crane %1: the rope measures %2, the plan is for %3: enter the rope lengths in the case</source>
            <translation>起重机 %1：实测绳长 %2，计划为 %3：请在工况中输入绳长</translation>
        </message>
        <message>
            <source>Travel min [m]</source>
            <translation>行程下限 [m]</translation>
        </message>
        <message>
            <source>CiA 402 cyclic synchronous position</source>
            <translation>CiA 402 循环同步位置</translation>
        </message>
        <message>
            <source>CiA 402 profile velocity</source>
            <translation>CiA 402 轮廓速度</translation>
        </message>
        <message>
            <source>ABB Drives profile</source>
            <translation>ABB 传动行规</translation>
        </message>
        <message>
            <source>PROFIdrive standard telegram 1</source>
            <translation>PROFIdrive 标准报文 1</translation>
        </message>
        <message>
            <source>Travel max [m]</source>
            <translation>行程上限 [m]</translation>
        </message>
        <message>
            <source>Max speed [m/s]</source>
            <translation>最大速度 [m/s]</translation>
        </message>
        <message>
            <source>Max accel. [m/s²]</source>
            <translation>最大加速度 [m/s²]</translation>
        </message>
        <message>
            <source>Tracking limit [m]</source>
            <translation>跟踪误差限值 [m]</translation>
        </message>
        <message>
            <source>Spacing error limit</source>
            <translation>间距误差限值</translation>
        </message>
        <message>
            <source>Cycle period</source>
            <translation>周期</translation>
        </message>
        <message>
            <source>Reference speed (100 %)</source>
            <translation>参考速度 (100 %)</translation>
        </message>
        <message>
            <source>Ramp time</source>
            <translation>斜坡时间</translation>
        </message>
        <message>
            <source>Speed lag</source>
            <translation>速度滞后</translation>
        </message>
        <message>
            <source>Dead time</source>
            <translation>纯滞后时间</translation>
        </message>
        <message>
            <source>Trim gain</source>
            <translation>位置修正增益</translation>
        </message>
        <message>
            <source>Trim limit</source>
            <translation>位置修正限幅</translation>
        </message>
        <message>
            <source>Position offset</source>
            <translation>位置偏移</translation>
        </message>
        <message>
            <source>Swing trip limit</source>
            <translation>摆角停机限值</translation>
        </message>
        <message>
            <source>Start swing limit</source>
            <translation>启动摆角限值</translation>
        </message>
        <message>
            <source>Tilt limit</source>
            <translation>倾斜限值</translation>
        </message>
        <message>
            <source>Jog speed [m/s]</source>
            <translation>点动速度 [m/s]</translation>
        </message>
        <message>
            <source>Rope offset [m]</source>
            <translation>绳长偏移 [m]</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveSettingsForm</name>
        <message>
            <source>Drives</source>
            <translation>驱动器</translation>
        </message>
        <message>
            <source>&lt;b&gt;Trolley %1&lt;/b&gt;</source>
            <translation>&lt;b&gt;小车 %1&lt;/b&gt;</translation>
        </message>
        <message>
            <source>Simulated (built-in)</source>
            <translation>仿真（内置）</translation>
        </message>
        <message>
            <source>Modbus TCP</source>
            <translation>Modbus TCP</translation>
        </message>
        <message>
            <source>Modbus RTU</source>
            <translation>Modbus RTU</translation>
        </message>
        <message>
            <source>In-process simulator, no hardware</source>
            <translation>进程内仿真器，无需硬件</translation>
        </message>
        <message>
            <source>host</source>
            <translation>主机</translation>
        </message>
        <message>
            <source>None</source>
            <translation>无</translation>
        </message>
        <message>
            <source>Even</source>
            <translation>偶校验</translation>
        </message>
        <message>
            <source>Odd</source>
            <translation>奇校验</translation>
        </message>
        <message>
            <source>unit </source>
            <translation>站号 </translation>
        </message>
        <message>
            <source>Trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>Limits</source>
            <translation>限值</translation>
        </message>
        <message>
            <source>Load drives file…</source>
            <translation>加载驱动器文件…</translation>
        </message>
        <message>
            <source>Save drives file…</source>
            <translation>保存驱动器文件…</translation>
        </message>
        <message>
            <source>A limit: changed only in commissioning mode (Drives tab), with the drives disconnected; each change is recorded.</source>
            <translation>限值：只能在调试模式（驱动器选项卡）中、驱动器断开时更改；每项更改都会被记录。</translation>
        </message>
        <message>
            <source>off</source>
            <translation>关</translation>
        </message>
        <message>
            <source>Trolleys</source>
            <translation>小车</translation>
        </message>
        <message>
            <source>Hoists</source>
            <translation>起升</translation>
        </message>
        <message>
            <source>Hoist drives (one per crane)</source>
            <translation>起升驱动（每台起重机一个）</translation>
        </message>
        <message>
            <source>Each crane&apos;s hoist as a drive of its own, its rope following its position. Turned on here: the built-in simulator&apos;s, at the case&apos;s ropes.</source>
            <translation>每台起重机的起升机构作为独立驱动，绳长随其位置变化。在此开启时：使用内置仿真器的起升驱动，绳长取工况的绳长。</translation>
        </message>
        <message>
            <source>&lt;b&gt;Hoist %1&lt;/b&gt;</source>
            <translation>&lt;b&gt;起升 %1&lt;/b&gt;</translation>
        </message>
        <message>
            <source>Hoist %1</source>
            <translation>起升 %1</translation>
        </message>
        <message>
            <source>max</source>
            <translation>最大</translation>
        </message>
        <message>
            <source>Rope direction</source>
            <translation>绳长方向</translation>
        </message>
        <message>
            <source>as counted</source>
            <translation>按计数方向</translation>
        </message>
        <message>
            <source>reversed</source>
            <translation>反向</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveSpeedForm</name>
        <message>
            <source>Scale [m/count]</source>
            <translation>比例系数 [m/计数]</translation>
        </message>
        <message>
            <source>Position sensor</source>
            <translation>位置传感器</translation>
        </message>
        <message>
            <source>Unit id</source>
            <translation>从站号</translation>
        </message>
        <message>
            <source>Register</source>
            <translation>寄存器</translation>
        </message>
        <message>
            <source>Width</source>
            <translation>位宽</translation>
        </message>
        <message>
            <source>Direction</source>
            <translation>方向</translation>
        </message>
        <message>
            <source>Speed-reference drive</source>
            <translation>速度给定型驱动器</translation>
        </message>
        <message>
            <source>Trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>external</source>
            <translation>外部</translation>
        </message>
        <message>
            <source>Read the trolley&apos;s position from a sensor of its own (an absolute encoder, a laser distance meter) rather than the drive&apos;s position word</source>
            <translation>从小车自身的传感器（绝对值编码器、激光测距仪）读取位置，而不是驱动器的位置字</translation>
        </message>
        <message>
            <source>the drive&apos;s</source>
            <translation>驱动器本身</translation>
        </message>
        <message>
            <source>16 bit</source>
            <translation>16 位</translation>
        </message>
        <message>
            <source>32 bit</source>
            <translation>32 位</translation>
        </message>
        <message>
            <source>as counted</source>
            <translation>按计数方向</translation>
        </message>
        <message>
            <source>reversed</source>
            <translation>反向</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriveStateChip</name>
        <message>
            <source>Drives: not connected</source>
            <translation>驱动器：未连接</translation>
        </message>
        <message>
            <source>Drives: connecting…</source>
            <translation>驱动器：连接中…</translation>
        </message>
        <message>
            <source>Drives: connected, not armed</source>
            <translation>驱动器：已连接，未使能</translation>
        </message>
        <message>
            <source>Drives: arming…</source>
            <translation>驱动器：使能中…</translation>
        </message>
        <message>
            <source>Drives: ARMED</source>
            <translation>驱动器：已使能</translation>
        </message>
        <message>
            <source>Drives: MOVING</source>
            <translation>驱动器：运动中</translation>
        </message>
        <message>
            <source>Drives: stopping…</source>
            <translation>驱动器：停止中…</translation>
        </message>
        <message>
            <source>Drives: STOPPED</source>
            <translation>驱动器：已停止</translation>
        </message>
        <message>
            <source>Drives: E-STOP latched</source>
            <translation>驱动器：急停已锁存</translation>
        </message>
        <message>
            <source>State of both trolley drives. Click for the drive console.</source>
            <translation>两台小车驱动器的状态。点击打开驱动器控制台。</translation>
        </message>
        <message>
            <source>Drives: stop latched</source>
            <translation>驱动器：停止已锁存</translation>
        </message>
        <message>
            <source>T1 · T2 not connected</source>
            <translation>T1 · T2 未连接</translation>
        </message>
        <message>
            <source>T%1 %2</source>
            <translation>T%1 %2</translation>
        </message>
        <message>
            <source>LINK DOWN</source>
            <translation>链路中断</translation>
        </message>
        <message>
            <source>Stop: %1</source>
            <translation>停止：%1</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::DriverTexts</name>
        <message>
            <source>controller {0}</source>
            <translation>控制器 {0}</translation>
        </message>
        <message>
            <source>{0}: link up</source>
            <translation>{0}：链路已建立</translation>
        </message>
        <message>
            <source>{0}: link lost ({1})</source>
            <translation>{0}：链路中断（{1}）</translation>
        </message>
        <message>
            <source>{0}: link lost: {1}</source>
            <translation>{0}：链路中断：{1}</translation>
        </message>
        <message>
            <source>{0}: write failed: {1}</source>
            <translation>{0}：写入失败：{1}</translation>
        </message>
        <message>
            <source>{0} rejected a write: {1}</source>
            <translation>{0} 拒绝了一次写入：{1}</translation>
        </message>
        <message>
            <source>{0}: {1}</source>
            <translation>{0}：{1}</translation>
        </message>
        <message>
            <source>{0}: no valid reply for {1} cycles (missed_reply_cycles = {2})</source>
            <translation>{0}：连续 {1} 个周期无有效应答（missed_reply_cycles = {2}）</translation>
        </message>
        <message>
            <source>{0} missed its reply deadline ({1}) in {2} consecutive cycles (allowed: fewer than missed_reply_cycles = {3}); last: {4}</source>
            <translation>{0} 连续 {2} 个周期未在应答时限（{1}）内应答（允许：少于 missed_reply_cycles = {3}）；最后一次：{4}</translation>
        </message>
        <message>
            <source>{0} answers again</source>
            <translation>{0} 恢复应答</translation>
        </message>
        <message>
            <source>{0}: link is down</source>
            <translation>{0}：链路已断开</translation>
        </message>
        <message>
            <source>{0}: no fresh reply yet</source>
            <translation>{0}：尚无新的应答</translation>
        </message>
        <message>
            <source>{0} is operation enabled by another master</source>
            <translation>{0} 已被另一主站使能运行</translation>
        </message>
        <message>
            <source>{0} reports {1}: fault reset first</source>
            <translation>{0} 报告 {1}：请先故障复位</translation>
        </message>
        <message>
            <source>{0} reports {1}</source>
            <translation>{0} 报告 {1}</translation>
        </message>
        <message>
            <source>{0} reports nothing</source>
            <translation>{0} 无任何状态报告</translation>
        </message>
        <message>
            <source>{0} reports {1} ({2})</source>
            <translation>{0} 报告 {1}（{2}）</translation>
        </message>
        <message>
            <source>{0} reports {1} (a stop not yet reset)</source>
            <translation>{0} 报告 {1}（停止尚未复位）</translation>
        </message>
        <message>
            <source>{0} is moving ({1}); arm only at standstill</source>
            <translation>{0} 正在移动（{1}）；只能在静止时使能</translation>
        </message>
        <message>
            <source>a disarm or fault reset is in progress</source>
            <translation>正在解除使能或故障复位</translation>
        </message>
        <message>
            <source>a disarm is in progress</source>
            <translation>正在解除使能</translation>
        </message>
        <message>
            <source>cannot connect: {0}</source>
            <translation>无法连接：{0}</translation>
        </message>
        <message>
            <source>already connected</source>
            <translation>已连接</translation>
        </message>
        <message>
            <source>connect already running</source>
            <translation>连接已在进行中</translation>
        </message>
        <message>
            <source>cannot disconnect: {0}</source>
            <translation>无法断开：{0}</translation>
        </message>
        <message>
            <source>disconnected</source>
            <translation>未连接</translation>
        </message>
        <message>
            <source>arm already running</source>
            <translation>使能已在进行中</translation>
        </message>
        <message>
            <source>not ready to arm: {0}</source>
            <translation>无法使能：{0}</translation>
        </message>
        <message>
            <source>{0} (latched by {1})</source>
            <translation>{0}（由{1}锁存）</translation>
        </message>
        <message>
            <source>{0} (latched by {1}: {2})</source>
            <translation>{0}（由{1}锁存：{2}）</translation>
        </message>
        <message>
            <source>cannot disarm: {0}</source>
            <translation>无法解除使能：{0}</translation>
        </message>
        <message>
            <source>reset already running</source>
            <translation>复位已在进行中</translation>
        </message>
        <message>
            <source>cannot reset: {0}</source>
            <translation>无法复位：{0}</translation>
        </message>
        <message>
            <source>{0} does not answer; the reset must be confirmed by both drives</source>
            <translation>{0} 无应答；复位必须由两台驱动器确认</translation>
        </message>
        <message>
            <source>{0} is operation enabled (another master may be moving it); nothing was written, reset once both drives are disabled</source>
            <translation>{0} 处于运行使能状态（可能正由另一主站驱动）；未写入任何指令，请在两台驱动器均禁用后再复位</translation>
        </message>
        <message>
            <source>{0} is moving ({1}); nothing was written, reset once both stand still</source>
            <translation>{0} 正在移动（{1}）；未写入任何指令，请在两台小车均静止后再复位</translation>
        </message>
        <message>
            <source>plan refused: {0}</source>
            <translation>计划被拒绝：{0}</translation>
        </message>
        <message>
            <source>plan refused: {0} (and {1} more)</source>
            <translation>计划被拒绝：{0}（另有 {1} 项）</translation>
        </message>
        <message>
            <source>cannot start: {0}</source>
            <translation>无法启动：{0}</translation>
        </message>
        <message>
            <source>a move is running</source>
            <translation>运动正在进行</translation>
        </message>
        <message>
            <source>move started: {0}</source>
            <translation>运动开始：{0}</translation>
        </message>
        <message>
            <source>cannot jog: {0}</source>
            <translation>无法点动：{0}</translation>
        </message>
        <message>
            <source>a run is still reporting</source>
            <translation>上一次运行仍在汇报结果</translation>
        </message>
        <message>
            <source>another call waits for this run</source>
            <translation>另一个调用正在等待本次运行</translation>
        </message>
        <message>
            <source>nothing to jog: the command is 0 and the trolleys stand still</source>
            <translation>无需点动：指令为 0 且小车静止</translation>
        </message>
        <message>
            <source>controller shut down</source>
            <translation>控制器已关闭</translation>
        </message>
        <message>
            <source>realtime priority {0} refused ({1}); running with normal scheduling</source>
            <translation>实时优先级 {0} 被拒绝（{1}）；以普通调度运行</translation>
        </message>
        <message>
            <source>{0} would come to rest at {1}, beyond drives[{2}].limits.travel_min_m = {3}</source>
            <translation>{0} 将停在 {1}，超出 drives[{2}].limits.travel_min_m = {3}</translation>
        </message>
        <message>
            <source>{0} would come to rest at {1}, beyond drives[{2}].limits.travel_max_m = {3}</source>
            <translation>{0} 将停在 {1}，超出 drives[{2}].limits.travel_max_m = {3}</translation>
        </message>
        <message>
            <source>jog command {0} is not a number in -1..1</source>
            <translation>点动指令 {0} 不是 -1..1 之间的数</translation>
        </message>
        <message>
            <source>jog refused: {0}</source>
            <translation>点动被拒绝：{0}</translation>
        </message>
        <message>
            <source>jog started ({0}, {1} impulses over {2}; at most {3}, {4})</source>
            <translation>点动开始（{0}，{1} 个脉冲，历时 {2}；最高 {3}，{4}）</translation>
        </message>
        <message>
            <source>no shaped stop: {0}; quick stop of both trolleys instead</source>
            <translation>无法整形停止：{0}；改为两台小车快速停止</translation>
        </message>
        <message>
            <source>shaped stop of both trolleys ({0}): {1}</source>
            <translation>两台小车整形停止（{0}）：{1}</translation>
        </message>
        <message>
            <source>shaped stop of both trolleys ({0}): {1}; coming to rest at {2}</source>
            <translation>两台小车整形停止（{0}）：{1}；将停在 {2}</translation>
        </message>
        <message>
            <source>no jog command for {0} (jog_heartbeat_ms = {1}): input lost or released</source>
            <translation>{0} 内无点动指令（jog_heartbeat_ms = {1}）：输入丢失或已松开</translation>
        </message>
        <message>
            <source>jog held back to stop inside the travel limits: {0}</source>
            <translation>点动受限，以便停在行程极限以内：{0}</translation>
        </message>
        <message>
            <source>x1 = {0}, x2 = {1}</source>
            <translation>x1 = {0}，x2 = {1}</translation>
        </message>
        <message>
            <source>both trolleys at rest after the shaped stop ({0}): quick stop, latched</source>
            <translation>整形停止后两台小车已静止（{0}）：快速停止，已锁存</translation>
        </message>
        <message>
            <source>both trolleys at rest after the shaped stop ({0}): the converters' normal stop (OFF1), latched</source>
            <translation>整形停止后两台小车已静止（{0}）：变频器正常停车（OFF1），已锁存</translation>
        </message>
        <message>
            <source>jog at rest, holding at {0}</source>
            <translation>点动结束，静止保持在 {0}</translation>
        </message>
        <message>
            <source>{0}: measured hook load {1} exceeds its limit {2} (crane.rated_loads.{3} = {4} x crane.tandem_derating = {5}) by {6}</source>
            <translation>{0}：实测吊钩载荷 {1} 超过其限值 {2}（crane.rated_loads.{3} = {4} × crane.tandem_derating = {5}），超出 {6}</translation>
        </message>
        <message>
            <source>crane {0}: predicted hook load {1} at t = {2} exceeds its limit {3}</source>
            <translation>起重机 {0}：预测吊钩载荷 {1}（t = {2}）超过其限值 {3}</translation>
        </message>
        <message>
            <source>jog acceleration held to {0} (the drives allow {1}): at {1}, {2}</source>
            <translation>点动加速度限制为 {0}（驱动器允许 {1}）：在 {1} 时，{2}</translation>
        </message>
        <message>
            <source>no jog: {0} with the payload hanging still</source>
            <translation>不允许点动：负载静止悬挂时{0}</translation>
        </message>
        <message>
            <source>no jog: even at {0}, {1}</source>
            <translation>不允许点动：即使在 {0} 时，{1}</translation>
        </message>
        <message>
            <source>run log: {0}</source>
            <translation>运行日志：{0}</translation>
        </message>
        <message>
            <source>run log write failed: {0}</source>
            <translation>运行日志写入失败：{0}</translation>
        </message>
        <message>
            <source>shaped stop continues ({0})</source>
            <translation>整形停止继续进行（{0}）</translation>
        </message>
        <message>
            <source>quick stop of both trolleys repeated ({0}): {1}</source>
            <translation>再次向两台小车发送快速停止（{0}）：{1}</translation>
        </message>
        <message>
            <source>E-STOP latched; nothing connected, nothing sent ({0})</source>
            <translation>急停已锁存；未连接任何驱动器，未发送任何指令（{0}）</translation>
        </message>
        <message>
            <source>stop: nothing connected ({0})</source>
            <translation>停止：未连接任何驱动器（{0}）</translation>
        </message>
        <message>
            <source>connect cancelled ({0}): {1}</source>
            <translation>连接已取消（{0}）：{1}</translation>
        </message>
        <message>
            <source>connect cancelled: {0}</source>
            <translation>连接已取消：{0}</translation>
        </message>
        <message>
            <source>quick stop of both trolleys ({0}): {1}</source>
            <translation>两台小车快速停止（{0}）：{1}</translation>
        </message>
        <message>
            <source>quick stop of both trolleys ({0}): {1}; no link is up</source>
            <translation>两台小车快速停止（{0}）：{1}；没有已建立的链路</translation>
        </message>
        <message>
            <source>disarm interrupted: {0}</source>
            <translation>解除使能被中断：{0}</translation>
        </message>
        <message>
            <source>reset interrupted: {0}</source>
            <translation>复位被中断：{0}</translation>
        </message>
        <message>
            <source>arming interrupted: {0}</source>
            <translation>使能被中断：{0}</translation>
        </message>
        <message>
            <source>standstill of both trolleys not confirmed within stop_timeout_ms = {0}</source>
            <translation>在 stop_timeout_ms = {0} 内未确认两台小车静止</translation>
        </message>
        <message>
            <source>{0}: standstill not confirmed (no reply); relying on its communication-loss watchdog</source>
            <translation>{0}：未确认静止（无应答）；依靠其通信丢失看门狗</translation>
        </message>
        <message>
            <source>{0} reports fault {1} (status {2})</source>
            <translation>{0} 报告故障 {1}（状态 {2}）</translation>
        </message>
        <message>
            <source>{0} left operation enabled on its own: status {1}</source>
            <translation>{0} 自行退出运行使能：状态 {1}</translation>
        </message>
        <message>
            <source>{0} holds target {1}, which this controller did not write (nearest of ours {2} away): another master is writing to it</source>
            <translation>{0} 的目标位置为 {1}，并非本控制器写入（与本控制器最近的目标相差 {2}）：另一主站正在写入</translation>
        </message>
        <message>
            <source>{0} holds target {1}, not the one this controller wrote to claim it: another master is arming it or holds it; nothing was enabled</source>
            <translation>{0} 的目标值为 {1}，并非本控制器为占用它而写入的值：另一主站正在使能或占用它；未使能任何驱动器</translation>
        </message>
        <message>
            <source>{0}: its communication-loss timeout reads {1}, this controller wrote {2}: another master changed it</source>
            <translation>{0}：其通信丢失超时读数为 {1}，本控制器写入的是 {2}：另一主站修改了它</translation>
        </message>
        <message>
            <source>{0}: its control word reads {1}, this controller wrote {2}: another master is writing to it</source>
            <translation>{0}：其控制字读数为 {1}，本控制器写入的是 {2}：另一主站正在写入它</translation>
        </message>
        <message>
            <source>{0} is under local control (status {1}, its remote bit clear): it takes no commands from this fieldbus; hand control back at the drive</source>
            <translation>{0} 处于本地控制（状态 {1}，其远程位为 0）：它不接受本现场总线的命令；请在驱动器上交回控制权</translation>
        </message>
        <message>
            <source>{0}: its fieldbus-loss parameters ({1}) could not be read: reconnect; nothing is armed without them</source>
            <translation>{0}：无法读取其现场总线丢失参数（{1}）：请重新连接；读不到这些参数则不会使能</translation>
        </message>
        <message>
            <source>{0}: {1} reads {2}, which does not stop the trolley should this controller fall silent: set it to {3}</source>
            <translation>{0}：{1} 读数为 {2}，本控制器失去通信时它不会停止小车：请设为 {3}</translation>
        </message>
        <message>
            <source>{0}: {1} reads {2}, not within 0 &lt; time &lt;= drives[{3}].comm_loss_timeout_ms = {4}: set it to at most {4} ms</source>
            <translation>{0}：{1} 读数为 {2}，不满足 0 &lt; 时间 &lt;= drives[{3}].comm_loss_timeout_ms = {4}：请设为不超过 {4} ms</translation>
        </message>
        <message>
            <source>{0}: tracking error {1} (actual {2}, commanded {3}) exceeds drives[{4}].limits.tracking_error_limit_m = {5}</source>
            <translation>{0}：跟踪误差 {1}（实际 {2}，指令 {3}）超过 drives[{4}].limits.tracking_error_limit_m = {5}</translation>
        </message>
        <message>
            <source>{0}: swing {1} (rope at {2}, at rest {3} for x2 - x1 = {4}) exceeds swing_limit_deg = {5}</source>
            <translation>{0}：摆角 {1}（绳角 {2}，x2 - x1 = {4} 时的静止角 {3}）超过 swing_limit_deg = {5}</translation>
        </message>
        <message>
            <source>payload tilt {0} at rest on the measured ropes ({1}, {2}; x2 - x1 = {3}) exceeds tilt_limit_deg = {4}</source>
            <translation>按实测绳长（{1}，{2}；x2 - x1 = {3}）静止时负载倾斜 {0}，超过 tilt_limit_deg = {4}</translation>
        </message>
        <message>
            <source>{0}: the rope measures {1}, the move was planned for {2} (rope_length_tolerance_m = {3}): a hoist moved during the move</source>
            <translation>{0}：实测绳长 {1}，移动按 {2} 规划（rope_length_tolerance_m = {3}）：移动中起升机构动作了</translation>
        </message>
        <message>
            <source>spacing error (x2 - x1) - (x2_cmd - x1_cmd) = {0} (x2 - x1 = {1}) exceeds spacing_error_limit_m = {2}</source>
            <translation>间距误差 (x2 - x1) - (x2_cmd - x1_cmd) = {0}（x2 - x1 = {1}）超过 spacing_error_limit_m = {2}</translation>
        </message>
        <message>
            <source>the trolleys did not come to rest at their end positions within settle_timeout_ms = {0}</source>
            <translation>小车未在 settle_timeout_ms = {0} 内停稳在终点位置</translation>
        </message>
        <message>
            <source>move completed in {0}; max tracking error {1}, max spacing error {2}</source>
            <translation>运动完成，用时 {0}；最大跟踪误差 {1}，最大间距误差 {2}</translation>
        </message>
        <message>
            <source>controller cycle ran {0} late (cycle {1})</source>
            <translation>控制周期延迟 {0}（周期 {1}）</translation>
        </message>
        <message>
            <source>{0}: no setpoint acknowledged for {1}, its watchdog trips at {2}</source>
            <translation>{0}：已有 {1} 未确认设定值，其看门狗在 {2} 时触发</translation>
        </message>
        <message>
            <source>{0}; {1}</source>
            <translation>{0}；{1}</translation>
        </message>
        <message>
            <source>both drives did not reach operation enabled within arm_timeout_ms = {0}</source>
            <translation>两台驱动器未在 arm_timeout_ms = {0} 内进入运行已使能</translation>
        </message>
        <message>
            <source>{0} reports {1} while arming</source>
            <translation>{0} 在使能过程中报告 {1}</translation>
        </message>
        <message>
            <source>both drives operation enabled, holding at {0}</source>
            <translation>两台驱动器运行已使能，保持在 {0}</translation>
        </message>
        <message>
            <source>arm failed, both drives disabled again: {0}</source>
            <translation>使能失败，两台驱动器已重新禁用：{0}</translation>
        </message>
        <message>
            <source>disarmed: both drives ready to switch on</source>
            <translation>已解除使能：两台驱动器准备接通</translation>
        </message>
        <message>
            <source>after the failed arm ({0}), a drive stayed operation enabled</source>
            <translation>使能失败后（{0}），有驱动器仍处于运行已使能</translation>
        </message>
        <message>
            <source>on disarm, a drive stayed operation enabled</source>
            <translation>解除使能时，有驱动器仍处于运行已使能</translation>
        </message>
        <message>
            <source>{0}: link lost during the reset</source>
            <translation>{0}：复位期间链路中断</translation>
        </message>
        <message>
            <source>{0} still reports {1}</source>
            <translation>{0} 仍报告 {1}</translation>
        </message>
        <message>
            <source>{0} still reports {1} ({2})</source>
            <translation>{0} 仍报告 {1}（{2}）</translation>
        </message>
        <message>
            <source>stop latch cleared: both drives confirm {0} / {1}</source>
            <translation>停止锁存已解除：两台驱动器确认 {0} / {1}</translation>
        </message>
        <message>
            <source>fault reset: both drives confirm {0} / {1}</source>
            <translation>故障复位：两台驱动器确认 {0} / {1}</translation>
        </message>
        <message>
            <source>fault reset not confirmed</source>
            <translation>故障复位未确认</translation>
        </message>
        <message>
            <source>fault reset not confirmed: {0}</source>
            <translation>故障复位未确认：{0}</translation>
        </message>
        <message>
            <source>{0}; the stop stays latched</source>
            <translation>{0}；停止保持锁存</translation>
        </message>
        <message>
            <source>stop latched: {0}</source>
            <translation>停止已锁存：{0}</translation>
        </message>
        <message>
            <source>operator stop</source>
            <translation>操作员停止</translation>
        </message>
        <message>
            <source>emergency stop</source>
            <translation>紧急停止</translation>
        </message>
        <message>
            <source>operator stop (Stop button)</source>
            <translation>操作员停止（停止按钮）</translation>
        </message>
        <message>
            <source>E-STOP pressed by the operator</source>
            <translation>操作员按下急停</translation>
        </message>
        <message>
            <source>a stop latched before the drive settings changed</source>
            <translation>驱动器设置更改前已锁存的停止</translation>
        </message>
        <message>
            <source>a stop latched before the drive settings changed ({0})</source>
            <translation>驱动器设置更改前已锁存的停止（{0}）</translation>
        </message>
        <message>
            <source>trolley %1</source>
            <translation>小车 %1</translation>
        </message>
        <message>
            <source>none</source>
            <translation>无</translation>
        </message>
        <message>
            <source>operator_stop</source>
            <translation>操作员停止</translation>
        </message>
        <message>
            <source>estop</source>
            <translation>急停</translation>
        </message>
        <message>
            <source>drive_fault</source>
            <translation>驱动器故障</translation>
        </message>
        <message>
            <source>drive_state_lost</source>
            <translation>驱动器退出运行</translation>
        </message>
        <message>
            <source>reply_timeout</source>
            <translation>应答超时</translation>
        </message>
        <message>
            <source>link_lost</source>
            <translation>链路丢失</translation>
        </message>
        <message>
            <source>tracking_error</source>
            <translation>跟踪误差</translation>
        </message>
        <message>
            <source>spacing_error</source>
            <translation>间距误差</translation>
        </message>
        <message>
            <source>stop_timeout</source>
            <translation>停止超时</translation>
        </message>
        <message>
            <source>settle_timeout</source>
            <translation>稳定超时</translation>
        </message>
        <message>
            <source>log_failed</source>
            <translation>运行日志写入失败</translation>
        </message>
        <message>
            <source>foreign_master</source>
            <translation>另一主站</translation>
        </message>
        <message>
            <source>swing_limit</source>
            <translation>摆角限值</translation>
        </message>
        <message>
            <source>internal</source>
            <translation>内部错误</translation>
        </message>
        <message>
            <source>jog_timeout</source>
            <translation>点动超时</translation>
        </message>
        <message>
            <source>hook_overload</source>
            <translation>吊钩超载</translation>
        </message>
        <message>
            <source>rope_changed</source>
            <translation>绳长已变</translation>
        </message>
        <message>
            <source>tilt_limit</source>
            <translation>倾斜超限</translation>
        </message>
        <message>
            <source>connecting</source>
            <translation>连接中</translation>
        </message>
        <message>
            <source>connected</source>
            <translation>已连接</translation>
        </message>
        <message>
            <source>arming</source>
            <translation>使能中</translation>
        </message>
        <message>
            <source>armed</source>
            <translation>已使能</translation>
        </message>
        <message>
            <source>running</source>
            <translation>运动中</translation>
        </message>
        <message>
            <source>stopping</source>
            <translation>停止中</translation>
        </message>
        <message>
            <source>stopped</source>
            <translation>已停止</translation>
        </message>
        <message>
            <source>jogging</source>
            <translation>点动中</translation>
        </message>
        <message>
            <source>decelerating</source>
            <translation>减速中</translation>
        </message>
        <message>
            <source>No fault</source>
            <translation>无故障</translation>
        </message>
        <message>
            <source>Generic error</source>
            <translation>一般错误</translation>
        </message>
        <message>
            <source>Continuous over-current</source>
            <translation>持续过电流</translation>
        </message>
        <message>
            <source>Short circuit / earth leakage</source>
            <translation>短路 / 接地漏电</translation>
        </message>
        <message>
            <source>Mains over-voltage</source>
            <translation>电网过电压</translation>
        </message>
        <message>
            <source>Mains under-voltage</source>
            <translation>电网欠电压</translation>
        </message>
        <message>
            <source>DC link over-voltage</source>
            <translation>直流母线过电压</translation>
        </message>
        <message>
            <source>DC link under-voltage</source>
            <translation>直流母线欠电压</translation>
        </message>
        <message>
            <source>Excess temperature device</source>
            <translation>设备温度过高</translation>
        </message>
        <message>
            <source>Excess temperature drive</source>
            <translation>驱动器温度过高</translation>
        </message>
        <message>
            <source>Data storage (EEPROM) fault</source>
            <translation>数据存储器故障</translation>
        </message>
        <message>
            <source>Motor blocked</source>
            <translation>电机堵转</translation>
        </message>
        <message>
            <source>Incremental sensor 1 fault</source>
            <translation>增量编码器 1 故障</translation>
        </message>
        <message>
            <source>Heartbeat/life guard error (communication loss)</source>
            <translation>心跳/寿命保护错误（通信丢失）</translation>
        </message>
        <message>
            <source>Following error</source>
            <translation>跟随误差</translation>
        </message>
        <message>
            <source>Reference limit</source>
            <translation>参考限位</translation>
        </message>
        <message>
            <source>Manufacturer-specific fault</source>
            <translation>制造商特定故障</translation>
        </message>
        <message>
            <source>Unknown fault</source>
            <translation>未知故障</translation>
        </message>
        <message>
            <source>no hoist drives to jog: the drives file has no drive with &quot;role&quot;: &quot;hoist&quot;</source>
            <translation>没有可点动的起升驱动器：驱动器文件中没有角色为起升的驱动器</translation>
        </message>
        <message>
            <source>hoist %1</source>
            <translation>起升 %1</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::Export</name>
        <message>
            <source>Unknown image type &quot;%1&quot;: use .png or .pdf.</source>
            <translation>未知的图像类型“%1”：请使用 .png 或 .pdf。</translation>
        </message>
        <message>
            <source>Could not write %1.</source>
            <translation>无法写入 %1。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::FieldEditor</name>
        <message>
            <source>time of impulse %1 (%2)</source>
            <translation>第 %1 个脉冲的时间（%2）</translation>
        </message>
        <message>
            <source>amplitude of impulse %1 (%2)</source>
            <translation>第 %1 个脉冲的幅值（%2）</translation>
        </message>
        <message>
            <source>sum of the amplitudes (%1)</source>
            <translation>幅值之和（%1）</translation>
        </message>
        <message>
            <source>value</source>
            <comment>in 0 &lt; value &lt;= 5</comment>
            <translation>值</translation>
        </message>
        <message>
            <source>%1 = %2 is not a finite number (allowed: %3)</source>
            <translation>%1 = %2 不是有限数（允许：%3）</translation>
        </message>
        <message>
            <source>%1 = %2 is out of range (allowed: %3)</source>
            <translation>%1 = %2 超出范围（允许：%3）</translation>
        </message>
        <message>
            <source>Allowed: %1</source>
            <translation>允许范围：%1</translation>
        </message>
        <message>
            <source>“%1” is outside what the field can hold</source>
            <translation>“%1”超出了该字段能容纳的范围</translation>
        </message>
        <message>
            <source>the field was left empty</source>
            <translation>该字段为空</translation>
        </message>
        <message>
            <source>“%1” is not a number</source>
            <translation>“%1”不是数字</translation>
        </message>
        <message>
            <source>%1; the field keeps %2</source>
            <translation>%1；该字段保持 %2</translation>
        </message>
        <message>
            <source>Enter or leaving the field applies a typed value; a decimal comma is read as a point.</source>
            <translation>按回车或离开字段后输入的数值才生效；小数逗号按小数点处理。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::HoistGroup</name>
        <message>
            <source>Phase, trimmed</source>
            <translation>按相位并修正</translation>
        </message>
        <message>
            <source>Phase only</source>
            <translation>仅按相位</translation>
        </message>
        <message>
            <source>Fixed times</source>
            <translation>固定时刻</translation>
        </message>
        <message>
            <source>Hoist during the move</source>
            <translation>运动中起升</translation>
        </message>
        <message>
            <source>Both ropes change their length during the move (move.hoist); the shaper follows the swing&apos;s period as it changes.</source>
            <translation>两根起升绳在运动中改变长度（move.hoist）；整形器跟随摆动周期的变化。</translation>
        </message>
        <message>
            <source>Hoist profile</source>
            <translation>起升曲线</translation>
        </message>
        <message>
            <source>Shaper while hoisting</source>
            <translation>起升时的整形</translation>
        </message>
        <message>
            <source>How the shaper&apos;s impulses follow the ropes (shaper.rope_schedule). Phase, trimmed: spaced in the swing&apos;s phase as its period changes, then trimmed on the model of the move (the default). Phase only: not trimmed. Fixed times: the shaper for the starting ropes.</source>
            <translation>整形器的脉冲如何跟随绳长（shaper.rope_schedule）。按相位并修正：随周期变化按摆动相位排布脉冲，再在运动模型上修正（默认）。仅按相位：不修正。固定时刻：按起始绳长设计的整形器。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::ImpulseTable</name>
        <message numerus="yes">
            <source>%1 judged against T = %2 s: %n impulse(s), duration %3 s, insensitivity I(%4 %) = %5</source>
            <translation>
                <numerusform>%1（以 T = %2 s 为参考）：%n 个脉冲，时长 %3 s，不敏感度 I(%4 %) = %5</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1 judged against T = %2 s: %n impulse(s), duration %3 s, V = %4 % there, above %5 %: no insensitivity band</source>
            <translation>
                <numerusform>%1（以 T = %2 s 为参考）：%n 个脉冲，时长 %3 s，该处 V = %4 %，高于 %5 %：无不敏感频带</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), duration %2 s; no period to judge it against</source>
            <translation>
                <numerusform>%1：%n 个脉冲，时长 %2 s；无参考周期可供评估</numerusform>
            </translation>
        </message>
        <message>
            <source>Time [s]</source>
            <translation>时间 [s]</translation>
        </message>
        <message>
            <source>Amplitude</source>
            <translation>幅值</translation>
        </message>
        <message>
            <source>Unshaped: one impulse of 1 at t = 0, no delay.</source>
            <translation>未整形：t = 0 处一个幅值为 1 的脉冲，无延时。</translation>
        </message>
        <message numerus="yes">
            <source>%1 for T = %2 s: %n impulse(s), duration %3 s, insensitivity I(%4 %) = %5</source>
            <translation>
                <numerusform>%1，T = %2 s：%n 个脉冲，时长 %3 s，不敏感度 I(%4 %) = %5</numerusform>
            </translation>
        </message>
        <message>
            <source>Add impulse</source>
            <translation>添加脉冲</translation>
        </message>
        <message>
            <source>Append an impulse %1 s after the last one; give it its amplitude (the amplitudes must sum to 1).</source>
            <translation>在最后一个脉冲之后 %1 s 处追加一个脉冲，并给出其幅值（各幅值之和须为 1）。</translation>
        </message>
        <message>
            <source>Remove impulse</source>
            <translation>删除脉冲</translation>
        </message>
        <message>
            <source>Remove the selected impulse (the last one when none is selected).</source>
            <translation>删除选中的脉冲（未选中时删除最后一个）。</translation>
        </message>
        <message>
            <source>Double-click a cell to edit it: times ascending from 0 s, amplitudes positive and summing to 1.</source>
            <translation>双击单元格进行编辑：时间从 0 s 起严格递增，幅值为正且总和为 1。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::InertiaDialog</name>
        <message>
            <source>Payload inertia from a rectangular block</source>
            <translation>按长方体计算负载转动惯量</translation>
        </message>
        <message>
            <source>Mass &lt;i&gt;m&lt;/i&gt;</source>
            <translation>质量 &lt;i&gt;m&lt;/i&gt;</translation>
        </message>
        <message>
            <source>&amp;Width &lt;i&gt;w&lt;/i&gt; (along the rail)</source>
            <translation>宽度 &lt;i&gt;w&lt;/i&gt;（沿轨道方向）(&amp;W)</translation>
        </message>
        <message>
            <source>&amp;Height &lt;i&gt;h&lt;/i&gt;</source>
            <translation>高度 &lt;i&gt;h&lt;/i&gt;(&amp;H)</translation>
        </message>
        <message>
            <source>&lt;i&gt;J&lt;/i&gt; = &lt;i&gt;m&lt;/i&gt;(&lt;i&gt;w&lt;/i&gt;² + &lt;i&gt;h&lt;/i&gt;²)/12</source>
            <translation>&lt;i&gt;J&lt;/i&gt; = &lt;i&gt;m&lt;/i&gt;(&lt;i&gt;w&lt;/i&gt;² + &lt;i&gt;h&lt;/i&gt;²)/12</translation>
        </message>
        <message>
            <source>Proposed: ropes fastened at the block&apos;s top corners, so w = 2a and h = 2b.</source>
            <translation>建议值：绳索固定在块体顶部两角，因此 w = 2a，h = 2b。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::MainWindow</name>
        <message>
            <source>Calibration applied: %1.</source>
            <translation>标定已应用：%1。</translation>
        </message>
        <message>
            <source>%1 %2 → %3</source>
            <translation>%1 %2 → %3</translation>
        </message>
        <message>
            <source>shaper %1 → %2</source>
            <translation>整形器 %1 → %2</translation>
        </message>
        <message>
            <source>nothing changed, the case already has the identified crane</source>
            <translation>无变化，工况已是辨识出的起重机</translation>
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), no period to judge it against (%2 gives none) · adds %3 s</source>
            <translation>
                <numerusform>%1：%n 个脉冲，无参考周期可供评估（%2 无法给出）· 增加 %3 s</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1: %n impulse(s), judged against T = %2 (%3) · adds %4 s</source>
            <translation>
                <numerusform>%1：%n 个脉冲，以 T = %2（%3）为参考评估 · 增加 %4 s</numerusform>
            </translation>
        </message>
        <message>
            <source>The translation for %1 is not available.</source>
            <translation>没有 %1 的翻译。</translation>
        </message>
        <message>
            <source>Open configuration</source>
            <translation>打开配置</translation>
        </message>
        <message>
            <source>&amp;File</source>
            <translation>文件(&amp;F)</translation>
        </message>
        <message>
            <source>Open &amp;preset</source>
            <translation>打开预设(&amp;P)</translation>
        </message>
        <message>
            <source>Open &amp;recent</source>
            <translation>最近打开(&amp;R)</translation>
        </message>
        <message>
            <source>&amp;Export</source>
            <translation>导出(&amp;E)</translation>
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
            <source>&amp;Drives</source>
            <translation>驱动器(&amp;D)</translation>
        </message>
        <message>
            <source>&amp;Help</source>
            <translation>帮助(&amp;H)</translation>
        </message>
        <message>
            <source>&amp;Open…</source>
            <translation>打开(&amp;O)…</translation>
        </message>
        <message>
            <source>Open a configuration (the CLI&apos;s JSON format) — %1</source>
            <translation>打开配置（命令行工具的 JSON 格式）— %1</translation>
        </message>
        <message>
            <source>&amp;Save</source>
            <translation>保存(&amp;S)</translation>
        </message>
        <message>
            <source>Save the configuration — %1</source>
            <translation>保存配置 — %1</translation>
        </message>
        <message>
            <source>Save &amp;as…</source>
            <translation>另存为(&amp;A)…</translation>
        </message>
        <message>
            <source>Export &amp;plot…</source>
            <translation>导出图表(&amp;P)…</translation>
        </message>
        <message>
            <source>Save the plot on the current tab as PNG or PDF</source>
            <translation>将当前选项卡的图表保存为 PNG 或 PDF</translation>
        </message>
        <message>
            <source>Export &amp;data (CSV)…</source>
            <translation>导出数据 (CSV)(&amp;D)…</translation>
        </message>
        <message>
            <source>Save both simulated runs sample by sample as CSV</source>
            <translation>将两次仿真的逐点数据保存为 CSV</translation>
        </message>
        <message>
            <source>Export comparison &amp;table (CSV)…</source>
            <translation>导出对比表 (CSV)(&amp;T)…</translation>
        </message>
        <message>
            <source>Export &amp;lift plan (PDF)…</source>
            <translation>导出吊装计划 (PDF)(&amp;L)…</translation>
        </message>
        <message>
            <source>Export lift plan</source>
            <translation>导出吊装计划</translation>
        </message>
        <message>
            <source>PDF document (*.pdf)</source>
            <translation>PDF 文档 (*.pdf)</translation>
        </message>
        <message>
            <source>The case has invalid fields: correct them before planning the lift.</source>
            <translation>工况中有无效字段：请先更正再编制吊装计划。</translation>
        </message>
        <message>
            <source>&amp;Quit</source>
            <translation>退出(&amp;Q)</translation>
        </message>
        <message>
            <source>E-STOP   Esc · F12</source>
            <translation>急停   Esc · F12</translation>
        </message>
        <message>
            <source>Emergency stop: quick-stops both trolleys at once.
Esc in this window, F12 anywhere in the application (also in dialogs).</source>
            <translation>紧急停止：同时快速停止两台小车。
在本窗口中按 Esc，在程序任何位置（包括对话框中）按 F12。</translation>
        </message>
        <message>
            <source>Go to the &amp;parameters</source>
            <translation>转到参数(&amp;P)</translation>
        </message>
        <message>
            <source>&amp;Keyboard shortcuts</source>
            <translation>键盘快捷键(&amp;K)</translation>
        </message>
        <message>
            <source>&amp;About dualcrane studio</source>
            <translation>关于 dualcrane studio(&amp;A)</translation>
        </message>
        <message>
            <source>Case</source>
            <translation>工况</translation>
        </message>
        <message>
            <source>Results</source>
            <translation>结果</translation>
        </message>
        <message>
            <source>Crane (plant)</source>
            <translation>吊车（被控对象）</translation>
        </message>
        <message>
            <source>Shaper design</source>
            <translation>整形器设计</translation>
        </message>
        <message>
            <source>Move and simulation</source>
            <translation>运动与仿真</translation>
        </message>
        <message>
            <source>Chosen shaper against the unshaped move</source>
            <translation>所选整形器与未整形运动对比</translation>
        </message>
        <message>
            <source>All shapers for this case (cf. paper Table 1)</source>
            <translation>本工况下的全部整形器（参见论文表 1）</translation>
        </message>
        <message>
            <source>Double-click or press Enter on a row to use that shaper.</source>
            <translation>双击某一行或按回车即可使用该整形器。</translation>
        </message>
        <message>
            <source>&amp;Trolley</source>
            <translation>小车(&amp;T)</translation>
        </message>
        <message>
            <source>&amp;Swing</source>
            <translation>摆动(&amp;S)</translation>
        </message>
        <message>
            <source>Se&amp;nsitivity</source>
            <translation>灵敏度(&amp;N)</translation>
        </message>
        <message>
            <source>&amp;Animation</source>
            <translation>动画(&amp;A)</translation>
        </message>
        <message>
            <source>&amp;Robustness</source>
            <translation>鲁棒性(&amp;R)</translation>
        </message>
        <message>
            <source>Trolley position, velocity and acceleration, unshaped and shaped</source>
            <translation>小车位置、速度与加速度：未整形与整形后</translation>
        </message>
        <message>
            <source>Rope angles and payload tilt, as deviations from equilibrium</source>
            <translation>绳索摆角与负载倾角（相对平衡位置的偏差）</translation>
        </message>
        <message>
            <source>Rope tensions: each crane&apos;s hook load</source>
            <translation>绳索张力：各吊车的吊钩载荷</translation>
        </message>
        <message>
            <source>Residual vibration of the shaper against frequency error</source>
            <translation>整形器残余振动随频率误差的变化</translation>
        </message>
        <message>
            <source>The two trolleys, ropes and payload to scale, playing the simulation</source>
            <translation>按比例绘制两台小车、绳索与负载，并播放仿真</translation>
        </message>
        <message>
            <source>Sweeps of plant-parameter errors against a fixed design</source>
            <translation>在设计固定时扫描被控对象参数误差</translation>
        </message>
        <message>
            <source>Connect, arm and run the move on the drives (simulated by default)</source>
            <translation>连接、使能驱动器并执行运动（默认使用仿真驱动器）</translation>
        </message>
        <message>
            <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;, &lt;b&gt;F12&lt;/b&gt;&lt;/td&gt;&lt;td&gt;E-STOP: quick-stop both trolleys (F12 works in dialogs too)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+O&lt;/b&gt; / &lt;b&gt;Ctrl+S&lt;/b&gt; / &lt;b&gt;Ctrl+Shift+S&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Open / save / save as&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Export the current plot (PNG, PDF)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Export the data (CSV)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1&lt;/b&gt; … &lt;b&gt;Ctrl+7&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Trolley, swing, hook loads, sensitivity, animation, robustness, drives&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Go to the parameters&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;, &lt;b&gt;↑&lt;/b&gt;/&lt;b&gt;↓&lt;/b&gt;, &lt;b&gt;PgUp&lt;/b&gt;/&lt;b&gt;PgDn&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Next field, step the value, step ×10&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Enter&lt;/b&gt; on a table row&lt;/td&gt;&lt;td&gt;Use that shaper&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Double-click a plot&lt;/td&gt;&lt;td&gt;Fit it again after zooming (wheel) or panning (drag)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F1&lt;/b&gt;&lt;/td&gt;&lt;td&gt;This list&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
            <translation>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;, &lt;b&gt;F12&lt;/b&gt;&lt;/td&gt;&lt;td&gt;急停：快速停止两台小车（F12 在对话框中同样有效）&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+O&lt;/b&gt; / &lt;b&gt;Ctrl+S&lt;/b&gt; / &lt;b&gt;Ctrl+Shift+S&lt;/b&gt;&lt;/td&gt;&lt;td&gt;打开 / 保存 / 另存为&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;导出当前图表（PNG、PDF）&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+E&lt;/b&gt;&lt;/td&gt;&lt;td&gt;导出数据（CSV）&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1&lt;/b&gt; … &lt;b&gt;Ctrl+7&lt;/b&gt;&lt;/td&gt;&lt;td&gt;小车、摆动、吊钩载荷、灵敏度、动画、鲁棒性、驱动器&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;转到参数&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;、&lt;b&gt;↑&lt;/b&gt;/&lt;b&gt;↓&lt;/b&gt;、&lt;b&gt;PgUp&lt;/b&gt;/&lt;b&gt;PgDn&lt;/b&gt;&lt;/td&gt;&lt;td&gt;下一字段、步进数值、步进 ×10&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;表格行上按 &lt;b&gt;Enter&lt;/b&gt;&lt;/td&gt;&lt;td&gt;使用该整形器&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;双击图表&lt;/td&gt;&lt;td&gt;缩放（滚轮）或平移（拖动）后重新适配&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F1&lt;/b&gt;&lt;/td&gt;&lt;td&gt;本列表&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
        </message>
        <message>
            <source>Keyboard shortcuts</source>
            <translation>键盘快捷键</translation>
        </message>
        <message>
            <source>About dualcrane studio</source>
            <translation>关于 dualcrane studio</translation>
        </message>
        <message>
            <source>&lt;h3&gt;dualcrane studio %1&lt;/h3&gt;&lt;p&gt;Moves one heavy payload with two overhead cranes, with input shaping after Lu, Wu, Fang and Sun (2018).&lt;/p&gt;&lt;p&gt;Licensed under the GNU GPL, version 3 or later.&lt;/p&gt;</source>
            <translation>&lt;h3&gt;dualcrane studio %1&lt;/h3&gt;&lt;p&gt;用两台桥式吊车协同吊运同一重物，采用 Lu、Wu、Fang、Sun（2018）的输入整形方法。&lt;/p&gt;&lt;p&gt;以 GNU GPL 第 3 版或更高版本授权。&lt;/p&gt;</translation>
        </message>
        <message>
            <source>Opened %1</source>
            <translation>已打开 %1</translation>
        </message>
        <message>
            <source>Could not open %1:
%2</source>
            <translation>无法打开 %1：
%2</translation>
        </message>
        <message>
            <source>Not saved: fix the marked values first.
%1</source>
            <translation>未保存：请先修正标记的数值。
%1</translation>
        </message>
        <message>
            <source>Could not save %1:
%2</source>
            <translation>无法保存 %1：
%2</translation>
        </message>
        <message>
            <source>Saved %1</source>
            <translation>已保存 %1</translation>
        </message>
        <message>
            <source>The current tab has no plot to export.</source>
            <translation>当前选项卡没有可导出的图表。</translation>
        </message>
        <message>
            <source>There is no preview to export yet.</source>
            <translation>还没有可导出的预览。</translation>
        </message>
        <message>
            <source>Unsaved changes</source>
            <translation>未保存的更改</translation>
        </message>
        <message>
            <source>The configuration has unsaved changes. Save them first?</source>
            <translation>配置有未保存的更改。是否先保存？</translation>
        </message>
        <message>
            <source>Configurations (*.json);;All files (*)</source>
            <translation>配置文件 (*.json);;所有文件 (*)</translation>
        </message>
        <message>
            <source>Save configuration</source>
            <translation>保存配置</translation>
        </message>
        <message>
            <source>Configurations (*.json)</source>
            <translation>配置文件 (*.json)</translation>
        </message>
        <message>
            <source>Export plot</source>
            <translation>导出图表</translation>
        </message>
        <message>
            <source>Choose a tab with a plot first (Ctrl+1 … Ctrl+4).</source>
            <translation>请先选择含有图表的选项卡（Ctrl+1 … Ctrl+4）。</translation>
        </message>
        <message>
            <source>PNG image (*.png);;PDF document (*.pdf)</source>
            <translation>PNG 图像 (*.png);;PDF 文档 (*.pdf)</translation>
        </message>
        <message>
            <source>Exported %1</source>
            <translation>已导出 %1</translation>
        </message>
        <message>
            <source>Export data</source>
            <translation>导出数据</translation>
        </message>
        <message>
            <source>CSV (*.csv)</source>
            <translation>CSV (*.csv)</translation>
        </message>
        <message>
            <source>Export comparison table</source>
            <translation>导出对比表</translation>
        </message>
        <message>
            <source>Open preset</source>
            <translation>打开预设</translation>
        </message>
        <message>
            <source>(none embedded)</source>
            <translation>（未内置）</translation>
        </message>
        <message>
            <source>untitled</source>
            <translation>未命名</translation>
        </message>
        <message>
            <source>%1[*] — dualcrane studio</source>
            <translation>%1[*] — dualcrane studio</translation>
        </message>
        <message>
            <source>The plots show the last valid input until the marked values are fixed.</source>
            <translation>在修正标记的数值之前，图表显示的是最后一次有效输入。</translation>
        </message>
        <message>
            <source>The preview could not be computed: %1</source>
            <translation>无法计算预览：%1</translation>
        </message>
        <message numerus="yes">
            <source>✖ %n value(s) refused — showing the last valid case</source>
            <translation>
                <numerusform>✖ %n 个数值被拒绝 — 显示最后一次有效工况</numerusform>
            </translation>
        </message>
        <message>
            <source>✖ Preview failed — showing the last valid case</source>
            <translation>✖ 预览失败 — 显示最后一次有效工况</translation>
        </message>
        <message>
            <source>● Computing…</source>
            <translation>● 计算中…</translation>
        </message>
        <message>
            <source>✔ Valid</source>
            <translation>✔ 有效</translation>
        </message>
        <message>
            <source>Periods: —</source>
            <translation>周期：—</translation>
        </message>
        <message>
            <source>Plant period: exact %1 · eq. 16 %2 · pendulum %3</source>
            <translation>对象周期：精确 %1 · 式 (16) %2 · 单摆 %3</translation>
        </message>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source>%1 designed for T = %2 (%3) · adds %4 s</source>
            <translation>%1 按 T = %2 设计（%3）· 增加 %4 s</translation>
        </message>
        <message>
            <source>preview %1 ms</source>
            <translation>预览 %1 ms</translation>
        </message>
        <message>
            <source>Impulses of the chosen shaper</source>
            <translation>所选整形器的脉冲</translation>
        </message>
        <message>
            <source>The case is locked while the drives are armed or moving.</source>
            <translation>驱动器使能或运动期间，工况已锁定。</translation>
        </message>
        <message>
            <source>E-STOP (%1): nothing connected, nothing was moving; latched for the next connect</source>
            <translation>急停（%1）：未连接任何设备，没有设备在运动；已锁存至下次连接</translation>
        </message>
        <message>
            <source>E-STOP (%1): quick stop sent; a drive whose link is down is left to its own watchdog</source>
            <translation>急停（%1）：已发送快速停止；链路中断的驱动器只能由其自身的看门狗停止</translation>
        </message>
        <message>
            <source>E-STOP (%1): quick stop sent to both drives</source>
            <translation>急停（%1）：已向两台驱动器发送快速停止</translation>
        </message>
        <message>
            <source>%1 (design)</source>
            <translation>%1（设计）</translation>
        </message>
        <message>
            <source>%1: typed value not applied yet (Enter applies it)</source>
            <translation>%1：输入的数值尚未生效（按回车生效）</translation>
        </message>
        <message>
            <source>%1: typed text refused</source>
            <translation>%1：输入的文本被拒绝</translation>
        </message>
        <message>
            <source>%1 refused</source>
            <translation>%1 被拒绝</translation>
        </message>
        <message>
            <source>the preview failed</source>
            <translation>预览失败</translation>
        </message>
        <message>
            <source>no preview yet</source>
            <translation>尚无预览</translation>
        </message>
        <message>
            <source>the preview of the edited case is still being computed</source>
            <translation>修改后工况的预览仍在计算中</translation>
        </message>
        <message>
            <source>Case locked while the drives are armed or moving: the preview is what they follow. Disarm, or stop, to edit.</source>
            <translation>驱动器使能或运动期间工况已锁定：驱动器按此预览运行。解除使能或停止后才能编辑。</translation>
        </message>
        <message>
            <source>Not closed: the drives are armed or moving. Stop or disarm them first.</source>
            <translation>未关闭：驱动器已使能或正在运动。请先停止或解除使能。</translation>
        </message>
        <message>
            <source>Not opened: the drives are armed or moving and follow the case shown. Stop or disarm them first.</source>
            <translation>未打开：驱动器已使能或正在运动，并按所示工况运行。请先停止或解除使能。</translation>
        </message>
        <message>
            <source>&amp;E-STOP (F12 works anywhere)</source>
            <translation>急停（F12 全局有效）(&amp;E)</translation>
        </message>
        <message>
            <source>Reset la&amp;yout</source>
            <translation>重置布局(&amp;Y)</translation>
        </message>
        <message>
            <source>&amp;Case</source>
            <translation>工况(&amp;C)</translation>
        </message>
        <message>
            <source>R&amp;esults</source>
            <translation>结果(&amp;E)</translation>
        </message>
        <message>
            <source>Hoo&amp;k loads</source>
            <translation>吊钩载荷(&amp;K)</translation>
        </message>
        <message>
            <source>Dr&amp;ives</source>
            <translation>驱动器(&amp;I)</translation>
        </message>
        <message>
            <source>Calibration not applied: the case is locked while the drives are armed; disarm first.</source>
            <translation>标定未应用：驱动器使能期间工况被锁定；请先解除使能。</translation>
        </message>
        <message>
            <source>A preset is loaded to start from: edit it, pick another (File ▸ Open preset) or open a case; the preview follows every edit, and the Drives tab runs it on the simulated crane.</source>
            <translation>已载入一个预设作为起点：可直接编辑，也可另选预设（文件 ▸ 打开预设）或打开一个工况；预览随每次编辑更新，“驱动器”选项卡在模拟吊车上运行它。</translation>
        </message>
        <message>
            <source>Designed sequence not applied: the case is locked while the drives are armed; disarm first.</source>
            <translation>未应用设计的序列：驱动器使能期间工况已锁定；请先解除使能。</translation>
        </message>
        <message>
            <source>Designed sequence not applied: %1</source>
            <translation>未应用设计的序列：%1</translation>
        </message>
        <message numerus="yes">
            <source>The designed sequence is the case&apos;s shaper now (custom, %n impulse(s)).</source>
            <translation>
                <numerusform>设计的序列现为本工况的整形器（自定义，%n 个脉冲）。</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>dualcrane::MetricsPanel</name>
        <message>
            <source>A rope goes slack (tension ≤ 0): the model no longer holds.</source>
            <translation>有绳索松弛（张力 ≤ 0）：模型不再成立。</translation>
        </message>
        <message>
            <source>Constraint residual %1 m: the simulation is not trustworthy.</source>
            <translation>约束残差 %1 m：仿真结果不可信。</translation>
        </message>
        <message>
            <source>Max constraint residual %1 m · shaper adds %2 s · preview %3 ms</source>
            <translation>最大约束残差 %1 m · 整形器增加 %2 s · 预览 %3 ms</translation>
        </message>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source>Change</source>
            <translation>变化</translation>
        </message>
        <message>
            <source>Swing θ1max</source>
            <translation>摆角 θ1max</translation>
        </message>
        <message>
            <source>Residual θ1res</source>
            <translation>残余 θ1res</translation>
        </message>
        <message>
            <source>Tilt θ3max</source>
            <translation>倾角 θ3max</translation>
        </message>
        <message>
            <source>Residual θ3res</source>
            <translation>残余 θ3res</translation>
        </message>
        <message>
            <source>Move ends</source>
            <translation>运动结束</translation>
        </message>
        <message>
            <source>Hook load min</source>
            <translation>吊钩载荷最小值</translation>
        </message>
        <message>
            <source>Hook load max</source>
            <translation>吊钩载荷最大值</translation>
        </message>
        <message>
            <source>Showing the last valid input: the edited values are refused (see the marked fields).</source>
            <translation>显示最后一次有效输入：编辑后的数值被拒绝（见标记的字段）。</translation>
        </message>
        <message>
            <source>Utilisation U1</source>
            <translation>利用率 U1</translation>
        </message>
        <message>
            <source>Utilisation U2</source>
            <translation>利用率 U2</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::MovePanel</name>
        <message>
            <source>Travel</source>
            <translation>行程</translation>
        </message>
        <message>
            <source>End position of x(t) = α(1 − e^(−βt²)).</source>
            <translation>x(t) = α(1 − e^(−βt²)) 的终点位置。</translation>
        </message>
        <message>
            <source>Rate</source>
            <translation>速率</translation>
        </message>
        <message>
            <source>How quickly x(t) = α(1 − e^(−βt²)) rises.</source>
            <translation>x(t) = α(1 − e^(−βt²)) 上升的快慢。</translation>
        </message>
        <message>
            <source>Distance</source>
            <translation>距离</translation>
        </message>
        <message>
            <source>Travel of both trolleys.</source>
            <translation>两台小车的行程。</translation>
        </message>
        <message>
            <source>Max velocity</source>
            <translation>最大速度</translation>
        </message>
        <message>
            <source>Cruise speed; a short move may not reach it.</source>
            <translation>巡航速度；短距离运动可能达不到。</translation>
        </message>
        <message>
            <source>Max acceleration</source>
            <translation>最大加速度</translation>
        </message>
        <message>
            <source>Acceleration and deceleration limit.</source>
            <translation>加速与减速的限值。</translation>
        </message>
        <message>
            <source>Max jerk</source>
            <translation>最大加加速度</translation>
        </message>
        <message>
            <source>Rate of change of acceleration (S-curve).</source>
            <translation>加速度的变化率（S 曲线）。</translation>
        </message>
        <message>
            <source>Simulated time</source>
            <translation>仿真时长</translation>
        </message>
        <message>
            <source>Length of the simulation; long enough to see the residual swing.</source>
            <translation>仿真的时长；应足够看到残余摆动。</translation>
        </message>
        <message>
            <source>Output step</source>
            <translation>输出步长</translation>
        </message>
        <message>
            <source>Spacing of the plotted samples (the integrator picks its own steps).</source>
            <translation>绘图采样点的间隔（积分器自行选择步长）。</translation>
        </message>
        <message>
            <source>Constant acceleration, cruise, constant deceleration.</source>
            <translation>匀加速、匀速、匀减速。</translation>
        </message>
        <message>
            <source>Seven segments with limited jerk.</source>
            <translation>限制加加速度的七段曲线。</translation>
        </message>
        <message>
            <source>&amp;Profile</source>
            <translation>轨迹类型(&amp;P)</translation>
        </message>
        <message>
            <source>Reference trajectory of both trolleys, before shaping.</source>
            <translation>两台小车整形前的参考轨迹。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::Names</name>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source>ZV</source>
            <translation>ZV</translation>
        </message>
        <message>
            <source>ZVD</source>
            <translation>ZVD</translation>
        </message>
        <message>
            <source>ZVDD</source>
            <translation>ZVDD</translation>
        </message>
        <message>
            <source>EI</source>
            <translation>EI</translation>
        </message>
        <message>
            <source>2-hump EI</source>
            <translation>双峰 EI</translation>
        </message>
        <message>
            <source>3-hump EI</source>
            <translation>三峰 EI</translation>
        </message>
        <message>
            <source>MZV</source>
            <translation>MZV</translation>
        </message>
        <message>
            <source>Three-equal</source>
            <translation>三等幅</translation>
        </message>
        <message>
            <source>The reference trajectory as it is, without shaping.</source>
            <translation>参考轨迹原样输出，不做整形。</translation>
        </message>
        <message>
            <source>Zero vibration: two impulses, the shortest delay (T/2), least robust.</source>
            <translation>零振动：两个脉冲，延时最短（T/2），鲁棒性最差。</translation>
        </message>
        <message>
            <source>Zero vibration and derivative: three impulses over one period.</source>
            <translation>零振动与零导数：一个周期内三个脉冲。</translation>
        </message>
        <message>
            <source>ZVD with a second derivative constraint: four impulses, 1.5 periods.</source>
            <translation>增加二阶导数约束的 ZVD：四个脉冲，1.5 个周期。</translation>
        </message>
        <message>
            <source>Extra insensitive: residual vibration allowed up to Vtol at the design frequency, for a wider band.</source>
            <translation>超不敏感：在设计频率处允许残余振动至 Vtol，以换取更宽的频带。</translation>
        </message>
        <message>
            <source>Two-hump extra insensitive: wider band, 1.5 periods.</source>
            <translation>双峰超不敏感：频带更宽，1.5 个周期。</translation>
        </message>
        <message>
            <source>Three-hump extra insensitive: widest band, two periods.</source>
            <translation>三峰超不敏感：频带最宽，两个周期。</translation>
        </message>
        <message>
            <source>Modified zero vibration: three impulses, shorter than ZVD, less robust.</source>
            <translation>改进零振动：三个脉冲，比 ZVD 短，鲁棒性较差。</translation>
        </message>
        <message>
            <source>The paper&apos;s &quot;complex&quot; shaper: three equal impulses at 0, T/3 and 2T/3.</source>
            <translation>论文中的“复合”整形器：在 0、T/3 和 2T/3 处的三个等幅脉冲。</translation>
        </message>
        <message>
            <source>Exact (linearised model)</source>
            <translation>精确（线性化模型）</translation>
        </message>
        <message>
            <source>Paper eq. 16</source>
            <translation>论文式 (16)</translation>
        </message>
        <message>
            <source>Single pendulum</source>
            <translation>单摆</translation>
        </message>
        <message>
            <source>exact</source>
            <translation>精确</translation>
        </message>
        <message>
            <source>eq. 16</source>
            <translation>式 (16)</translation>
        </message>
        <message>
            <source>pendulum</source>
            <translation>单摆</translation>
        </message>
        <message>
            <source>Exponential (paper)</source>
            <translation>指数型（论文）</translation>
        </message>
        <message>
            <source>Trapezoidal velocity</source>
            <translation>梯形速度</translation>
        </message>
        <message>
            <source>S-curve (jerk-limited)</source>
            <translation>S 曲线（限加加速度）</translation>
        </message>
        <message>
            <source>Custom</source>
            <translation>自定义</translation>
        </message>
        <message>
            <source>Impulses of your own (shaper.times, shaper.amplitudes), edited in the impulse table or from a file, e.g. one dualcrane design wrote. Chosen without any, it starts from the shaper shown.</source>
            <translation>自定义脉冲序列（shaper.times、shaper.amplitudes）：在脉冲表中编辑，或来自文件，例如 dualcrane design 写出的文件。选择时若还没有脉冲，则从当前显示的整形器开始。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::NumberText</name>
        <message>
            <source>“%1” has more than one separator: type the number without thousands separators, with one decimal point (e.g. 1234.5)</source>
            <translation>“%1”含有多个分隔符：请输入不带千位分隔符、只有一个小数点的数字（例如 1234.5）</translation>
        </message>
        <message>
            <source>“%1” is not a number</source>
            <translation>“%1”不是数字</translation>
        </message>
        <message>
            <source>“%1” is ambiguous: is the comma a decimal point or a thousands separator? Type it with a point (e.g. %2) or without separators (e.g. %3)</source>
            <translation>“%1”有歧义：逗号是小数点还是千位分隔符？请用小数点输入（例如 %2）或不带分隔符输入（例如 %3）</translation>
        </message>
        <message>
            <source>“%1” is out of range</source>
            <translation>“%1”超出范围</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::ParamTable</name>
        <message>
            <source>Rope length</source>
            <translation>绳长</translation>
        </message>
        <message>
            <source>Length of each of the two hoist ropes, trolley to attachment point.</source>
            <translation>两根起升绳各自的长度，从小车到吊点。</translation>
        </message>
        <message>
            <source>Rope length (crane 2)</source>
            <translation>绳长（起重机 2）</translation>
        </message>
        <message>
            <source>Crane 2&apos;s rope, trolley to attachment point; the same as crane 1&apos;s unless set apart.</source>
            <translation>起重机 2 的起升绳，从小车到吊点；未单独设定时与起重机 1 的相同。</translation>
        </message>
        <message>
            <source>Attachment half-span</source>
            <translation>吊点半跨距</translation>
        </message>
        <message>
            <source>Half the distance between the two rope attachment points A1, A2 on the payload.</source>
            <translation>负载上两个吊点 A1、A2 之间距离的一半。</translation>
        </message>
        <message>
            <source>Centre-of-mass offset</source>
            <translation>质心偏距</translation>
        </message>
        <message>
            <source>Distance of the payload&apos;s centre of mass from the line A1A2, positive away from the trolleys (below the line when the payload is level).</source>
            <translation>负载质心到直线 A1A2 的距离，远离小车方向为正（负载水平时位于该线下方）。</translation>
        </message>
        <message>
            <source>Trolley spacing</source>
            <translation>小车间距</translation>
        </message>
        <message>
            <source>Distance x2 - x1 between the two trolleys at rest.</source>
            <translation>静止时两台小车之间的距离 x2 - x1。</translation>
        </message>
        <message>
            <source>Payload mass</source>
            <translation>负载质量</translation>
        </message>
        <message>
            <source>Mass of the payload carried by both cranes.</source>
            <translation>由两台吊车共同吊运的负载质量。</translation>
        </message>
        <message>
            <source>Payload moment of inertia</source>
            <translation>负载转动惯量</translation>
        </message>
        <message>
            <source>Moment of inertia of the payload about its centre of mass (the paper&apos;s model has J = 0).</source>
            <translation>负载绕其质心的转动惯量（论文模型中 J = 0）。</translation>
        </message>
        <message>
            <source>Trolley 1 mass</source>
            <translation>小车 1 质量</translation>
        </message>
        <message>
            <source>Mass of trolley 1; enters only its drive force.</source>
            <translation>小车 1 的质量；只影响其驱动力。</translation>
        </message>
        <message>
            <source>Trolley 2 mass</source>
            <translation>小车 2 质量</translation>
        </message>
        <message>
            <source>Mass of trolley 2; enters only its drive force.</source>
            <translation>小车 2 的质量；只影响其驱动力。</translation>
        </message>
        <message>
            <source>Gravity</source>
            <translation>重力加速度</translation>
        </message>
        <message>
            <source>Gravitational acceleration.</source>
            <translation>重力加速度。</translation>
        </message>
        <message>
            <source>Rope length after hoisting (crane 1)</source>
            <translation>起升后绳长（起重机 1）</translation>
        </message>
        <message>
            <source>Rope length after hoisting (crane 2)</source>
            <translation>起升后绳长（起重机 2）</translation>
        </message>
        <message>
            <source>Crane 1&apos;s rope length at the end of the hoist.</source>
            <translation>起升结束时起重机 1 的绳长。</translation>
        </message>
        <message>
            <source>Crane 2&apos;s rope length at the end of the hoist.</source>
            <translation>起升结束时起重机 2 的绳长。</translation>
        </message>
        <message>
            <source>Hoist speed</source>
            <translation>起升速度</translation>
        </message>
        <message>
            <source>Speed limit of each rope&apos;s change of length.</source>
            <translation>每根绳长度变化的速度上限。</translation>
        </message>
        <message>
            <source>Hoist acceleration</source>
            <translation>起升加速度</translation>
        </message>
        <message>
            <source>Acceleration limit of each rope&apos;s change of length.</source>
            <translation>每根绳长度变化的加速度上限。</translation>
        </message>
        <message>
            <source>Hoist jerk</source>
            <translation>起升加加速度</translation>
        </message>
        <message>
            <source>Jerk limit of the S-curve hoist profile.</source>
            <translation>S 曲线起升的加加速度上限。</translation>
        </message>
        <message>
            <source>Hoist start</source>
            <translation>起升开始</translation>
        </message>
        <message>
            <source>When the hoists start, counted from the start of the move.</source>
            <translation>起升开始的时刻，从运动开始起计。</translation>
        </message>
        <message>
            <source>Crane 1 rated load</source>
            <translation>起重机 1 额定载荷</translation>
        </message>
        <message>
            <source>Crane 2 rated load</source>
            <translation>起重机 2 额定载荷</translation>
        </message>
        <message>
            <source>Rated load of crane 1 (its hook); with tandem_derating the limit of its hook load.</source>
            <translation>起重机 1（其吊钩）的额定载荷；乘以 tandem_derating 即其吊钩载荷的限值。</translation>
        </message>
        <message>
            <source>Rated load of crane 2 (its hook); with tandem_derating the limit of its hook load.</source>
            <translation>起重机 2（其吊钩）的额定载荷；乘以 tandem_derating 即其吊钩载荷的限值。</translation>
        </message>
        <message>
            <source>Tandem derating</source>
            <translation>双机抬吊折减系数</translation>
        </message>
        <message>
            <source>Fraction of its rating each crane may carry in the tandem lift (0.75-0.8 is common).</source>
            <translation>双机抬吊中每台起重机可承担的额定载荷比例（常用 0.75-0.8）。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::ParameterPanel</name>
        <message>
            <source>Compute J for a rectangular block: J = m (w² + h²) / 12</source>
            <translation>按长方体计算 J：J = m (w² + h²) / 12</translation>
        </message>
        <message>
            <source>Inertia of a rectangular block</source>
            <translation>长方体的转动惯量</translation>
        </message>
        <message>
            <source>Block…</source>
            <translation>矩形块…</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::PeriodDisplay</name>
        <message>
            <source>design %1</source>
            <translation>设计 %1</translation>
        </message>
        <message>
            <source>Exact (linearised)</source>
            <translation>精确（线性化）</translation>
        </message>
        <message>
            <source>Paper eq. 16</source>
            <translation>论文式 (16)</translation>
        </message>
        <message>
            <source>Single pendulum</source>
            <translation>单摆</translation>
        </message>
        <message>
            <source>Small-swing period of the full one-degree-of-freedom model, linearised about its equilibrium; includes the payload inertia J.</source>
            <translation>完整单自由度模型在平衡点线性化后的小摆幅周期；包含负载转动惯量 J。</translation>
        </message>
        <message>
            <source>The paper&apos;s approximation (eq. 16): equal trolley speeds, θ1 ≈ −θ2, θ3 ≈ 0, J = 0.</source>
            <translation>论文的近似（式 16）：两车速度相同，θ1 ≈ −θ2，θ3 ≈ 0，J = 0。</translation>
        </message>
        <message>
            <source>2π √(l/g): what a single-crane shaper would assume.</source>
            <translation>2π √(l/g)：单吊车整形器所采用的假设。</translation>
        </message>
        <message>
            <source>n/a</source>
            <comment>no period</comment>
            <translation>不适用</translation>
        </message>
        <message>
            <source>eq. 16 has no real value here (a square root of a negative number)</source>
            <translation>式 (16) 在此没有实数值（负数开平方）</translation>
        </message>
        <message>
            <source>eq. 16 has no meaning here: its numerator is %1 m ≤ 0 (the centre of mass is at or beyond the payload&apos;s centre of rotation); use the exact period</source>
            <translation>式 (16) 在此没有意义：其分子为 %1 m ≤ 0（质心位于负载瞬时转动中心处或以外）；请使用精确周期</translation>
        </message>
        <message>
            <source>eq. 16 assumes small rope angles, but θ1 = %1° at rest</source>
            <translation>式 (16) 假设绳索摆角很小，但静止时 θ1 = %1°</translation>
        </message>
        <message>
            <source>eq. 16 ignores the payload inertia J = %1</source>
            <translation>式 (16) 忽略了负载转动惯量 J = %1</translation>
        </message>
        <message>
            <source>eq. 16 gives %1, the exact period %2 (%3 %)</source>
            <translation>式 (16) 给出 %1，精确周期为 %2（%3 %）</translation>
        </message>
        <message>
            <source>; </source>
            <comment>between the reasons of the eq. 16 note</comment>
            <translation>；</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::Presets</name>
        <message>
            <source>Paper simulation (§4.1: l = 10 m, D = 6 m)</source>
            <translation>论文仿真（§4.1：l = 10 m，D = 6 m）</translation>
        </message>
        <message>
            <source>Paper experiment (§4.2: l = 1 m, D = 0.63 m)</source>
            <translation>论文实验（§4.2：l = 1 m，D = 0.63 m）</translation>
        </message>
        <message>
            <source>Travel while hoisting (ropes 10 → 6 m, D = 6 m)</source>
            <translation>边行走边起升（绳长 10 → 6 m，D = 6 m）</translation>
        </message>
        <message>
            <source>Simulated drives, in-process (%1)</source>
            <translation>进程内模拟驱动器（%1）</translation>
        </message>
        <message>
            <source>Drive simulator over Modbus TCP (%1)</source>
            <translation>经 Modbus TCP 连接的驱动器模拟器（%1）</translation>
        </message>
        <message>
            <source>Drive simulator over Modbus RTU (%1)</source>
            <translation>经 Modbus RTU 连接的驱动器模拟器（%1）</translation>
        </message>
        <message>
            <source>Drive simulator over Modbus TCP, %1 (%2)</source>
            <translation>经 Modbus TCP 连接的驱动器模拟器，%1（%2）</translation>
        </message>
        <message>
            <source>Example for real drives (%1)</source>
            <translation>真实驱动器示例（%1）</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::RatingGroup</name>
        <message>
            <source>Ratings</source>
            <translation>额定值</translation>
        </message>
        <message>
            <source>Cranes rated</source>
            <translation>设定额定载荷</translation>
        </message>
        <message>
            <source>Checked: each crane&apos;s rated load (crane.rated_loads) holds its hook load to rated load × derating in the plots, the comparison table and the checks before a move. Unchecked: the cranes are not rated and no hook load is checked.</source>
            <translation>勾选：每台起重机的额定载荷（crane.rated_loads）在曲线、对比表和运动前的检查中把其吊钩载荷限制在额定载荷 × 折减系数以内。不勾选：起重机未设定额定载荷，不检查吊钩载荷。</translation>
        </message>
        <message>
            <source>What each crane may carry in the tandem lift: its rated load and the tandem derating.</source>
            <translation>双机抬吊中每台起重机可承担的载荷：其额定载荷和双机抬吊折减系数。</translation>
        </message>
        <message>
            <source>Locked: changed only in commissioning mode (Drives tab), with the drives disconnected; each change is recorded.</source>
            <translation>已锁定：只能在调试模式（驱动器选项卡）中、驱动器断开时更改；每项更改都会被记录。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::RecentFiles</name>
        <message>
            <source>(none)</source>
            <translation>（无）</translation>
        </message>
        <message>
            <source>&amp;Clear list</source>
            <translation>清空列表(&amp;C)</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::RobustDesignPanel</name>
        <message>
            <source>Residual limit</source>
            <translation>残余摆角限值</translation>
        </message>
        <message>
            <source>Add at least one uncertain parameter.</source>
            <translation>请至少添加一个不确定参数。</translation>
        </message>
        <message>
            <source>Row %1: %2 is already in the box (each parameter once).</source>
            <translation>第 %1 行：%2 已在不确定区间中（每个参数只能出现一次）。</translation>
        </message>
        <message>
            <source>Row %1 refused: %2</source>
            <translation>第 %1 行被拒绝：%2</translation>
        </message>
        <message>
            <source>No valid configuration yet: nothing to design for.</source>
            <translation>尚无有效配置：无法设计。</translation>
        </message>
        <message>
            <source>Not designed: %1</source>
            <translation>未设计：%1</translation>
        </message>
        <message>
            <source>Designing over %1…</source>
            <translation>正在按 %1 设计…</translation>
        </message>
        <message>
            <source>Design cancelled. The case is unchanged.</source>
            <translation>设计已取消。工况未改变。</translation>
        </message>
        <message>
            <source>Design failed: %1</source>
            <translation>设计失败：%1</translation>
        </message>
        <message>
            <source>Designed in %1 s (%2 simulations): %3 impulses, %4 s, worst residual %5° on the %6 grid; the period spans %7 to %8 s over the box.</source>
            <translation>设计用时 %1 s（%2 次仿真）：%3 个脉冲，%4 s，%6 网格上最大残余摆角 %5°；区间内周期为 %7 至 %8 s。</translation>
        </message>
        <message>
            <source>failed</source>
            <translation>失败</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>是</translation>
        </message>
        <message>
            <source>no</source>
            <translation>否</translation>
        </message>
        <message>
            <source>Designed</source>
            <translation>设计的序列</translation>
        </message>
        <message>
            <source>No sequence found keeps the worst residual within %1° on the grid; the best reaches %2°.</source>
            <translation>没有找到在网格上最大残余摆角不超过 %1° 的序列；最好的为 %2°。</translation>
        </message>
        <message>
            <source>The designed sequence (%1 s) meets %2°; no classical shaper does on this box.</source>
            <translation>设计的序列（%1 s）满足 %2°；在此区间内没有经典整形器满足。</translation>
        </message>
        <message>
            <source>%1 s: shorter than the shortest classical shaper within the limit, %2 (%3 s, worst %4°).</source>
            <translation>%1 s：比满足限值的最短经典整形器 %2（%3 s，最大 %4°）更短。</translation>
        </message>
        <message>
            <source>%1 s: none is shorter than the shortest classical shaper within the limit, %2 (%3 s, worst %4°).</source>
            <translation>%1 s：不比满足限值的最短经典整形器 %2（%3 s，最大 %4°）更短。</translation>
        </message>
        <message>
            <source>The width as a percentage of the case&apos;s value, or absolute in the parameter&apos;s unit</source>
            <translation>幅度：本工况参数值的百分比，或以参数单位表示的绝对值</translation>
        </message>
        <message>
            <source>Worst: the largest residual swing θ1 on the verification grid of the box; every classical shaper designed at the case&apos;s values, on the same grid</source>
            <translation>最大值：区间校核网格上最大的残余摆角 θ1；各经典整形器按本工况的数值设计，在同一网格上校核</translation>
        </message>
        <message>
            <source>Restart design</source>
            <translation>重新设计</translation>
        </message>
        <message>
            <source>Design</source>
            <translation>设计</translation>
        </message>
        <message>
            <source>Robust design</source>
            <translation>鲁棒设计</translation>
        </message>
        <message>
            <source>The shortest impulse sequence whose residual swing stays within the limit anywhere in the box, checked on the full model with the case&apos;s move.</source>
            <translation>在整个不确定区间内残余摆角均不超过限值的最短脉冲序列，用完整模型和本工况的运动校核。</translation>
        </message>
        <message>
            <source>Parameter</source>
            <translation>参数</translation>
        </message>
        <message>
            <source>Given as</source>
            <translation>给定方式</translation>
        </message>
        <message>
            <source>Width</source>
            <translation>幅度</translation>
        </message>
        <message>
            <source>± %</source>
            <translation>± %</translation>
        </message>
        <message>
            <source>± absolute</source>
            <translation>± 绝对值</translation>
        </message>
        <message>
            <source>Add parameter</source>
            <translation>添加参数</translation>
        </message>
        <message>
            <source>Remove parameter</source>
            <translation>移除参数</translation>
        </message>
        <message>
            <source>Cancel</source>
            <translation>取消</translation>
        </message>
        <message>
            <source>Use as the case&apos;s shaper</source>
            <translation>用作本工况的整形器</translation>
        </message>
        <message>
            <source>Time [s]</source>
            <translation>时间 [s]</translation>
        </message>
        <message>
            <source>Amplitude</source>
            <translation>幅值</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>Duration [s]</source>
            <translation>时长 [s]</translation>
        </message>
        <message>
            <source>Worst [°]</source>
            <translation>最大值 [°]</translation>
        </message>
        <message>
            <source>≤ limit</source>
            <translation>≤ 限值</translation>
        </message>
        <message>
            <source>Choose the uncertain parameters and press Design.</source>
            <translation>选择不确定参数，然后按“设计”。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::RobustnessPanel</name>
        <message>
            <source>a whole number, %1</source>
            <translation>整数，%1</translation>
        </message>
        <message>
            <source>Sweep (plant errors, design fixed at nominal)</source>
            <translation>扫描（对象误差，设计固定为标称值）</translation>
        </message>
        <message>
            <source>to</source>
            <translation>至</translation>
        </message>
        <message>
            <source>steps</source>
            <translation>步</translation>
        </message>
        <message>
            <source>Parameter</source>
            <translation>参数</translation>
        </message>
        <message>
            <source>Range</source>
            <translation>范围</translation>
        </message>
        <message>
            <source>Second parameter (2-D map)</source>
            <translation>第二参数（二维图）</translation>
        </message>
        <message>
            <source>Parameter 2</source>
            <translation>参数 2</translation>
        </message>
        <message>
            <source>Range 2</source>
            <translation>范围 2</translation>
        </message>
        <message>
            <source>Metric</source>
            <translation>指标</translation>
        </message>
        <message>
            <source>All shapers (1-D)</source>
            <translation>全部整形器（一维）</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>Run sweep</source>
            <translation>开始扫描</translation>
        </message>
        <message>
            <source>Cancel</source>
            <translation>取消</translation>
        </message>
        <message>
            <source>1-D sweep</source>
            <translation>一维扫描</translation>
        </message>
        <message>
            <source>2-D map</source>
            <translation>二维图</translation>
        </message>
        <message>
            <source>Choose what to sweep and press Run.</source>
            <translation>选择扫描内容并按“开始扫描”。</translation>
        </message>
        <message>
            <source>Sweep shown; press Run to sweep again.</source>
            <translation>已显示扫描结果；按“开始扫描”重新扫描。</translation>
        </message>
        <message>
            <source>Residual swing θ1res</source>
            <translation>残余摆角 θ1res</translation>
        </message>
        <message>
            <source>Peak swing θ1max</source>
            <translation>最大摆角 θ1max</translation>
        </message>
        <message>
            <source>Residual payload tilt θ3res</source>
            <translation>残余负载倾角 θ3res</translation>
        </message>
        <message>
            <source>Peak payload tilt θ3max</source>
            <translation>最大负载倾角 θ3max</translation>
        </message>
        <message>
            <source>Peak rope tension</source>
            <translation>最大绳索张力</translation>
        </message>
        <message>
            <source>Lowest rope tension</source>
            <translation>最小绳索张力</translation>
        </message>
        <message>
            <source>The configuration changed: press Run to sweep it.</source>
            <translation>配置已更改：按“开始扫描”重新扫描。</translation>
        </message>
        <message>
            <source>%1: the range must go from a lower to a higher value (%2 to %3).</source>
            <translation>%1：范围必须从小到大（%2 至 %3）。</translation>
        </message>
        <message>
            <source>No valid configuration yet: nothing to sweep.</source>
            <translation>尚无有效配置：无可扫描内容。</translation>
        </message>
        <message>
            <source>The two sweep parameters must differ.</source>
            <translation>两个扫描参数必须不同。</translation>
        </message>
        <message>
            <source>Invalid second parameter.</source>
            <translation>第二参数无效。</translation>
        </message>
        <message>
            <source>Sweeping %1 point(s)…</source>
            <translation>正在扫描 %1 个点…</translation>
        </message>
        <message>
            <source>Cancelling…</source>
            <translation>正在取消…</translation>
        </message>
        <message>
            <source>Sweep failed: %1</source>
            <translation>扫描失败：%1</translation>
        </message>
        <message>
            <source>Cancelled. The plots still show the previous sweep.</source>
            <translation>已取消。图表仍显示上一次扫描。</translation>
        </message>
        <message numerus="yes">
            <source>%n point(s) in %1 s.</source>
            <translation>
                <numerusform>%n 个点，用时 %1 s。</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n point(s) could not be simulated (left blank), e.g.: %1</source>
            <translation>
                <numerusform>%n 个点无法仿真（留空），例如：%1</numerusform>
            </translation>
        </message>
        <message>
            <source>Restart sweep</source>
            <translation>重新扫描</translation>
        </message>
        <message>
            <source>Run a sweep to see how each shaper copes with plant errors</source>
            <translation>运行一次扫描，查看各整形器如何应对对象误差</translation>
        </message>
        <message>
            <source>Tick “Second parameter” and run a sweep for a 2-D map</source>
            <translation>勾选“第二参数”并运行扫描以得到二维图</translation>
        </message>
        <message>
            <source>nominal %1</source>
            <translation>标称 %1</translation>
        </message>
        <message>
            <source>%1 vs %2 (design at nominal)</source>
            <translation>%1 对 %2（设计为标称值）</translation>
        </message>
        <message>
            <source>nominal</source>
            <translation>标称</translation>
        </message>
        <message>
            <source>%1, %2 shaper (design at nominal)</source>
            <translation>%1，%2 整形器（设计为标称值）</translation>
        </message>
        <message>
            <source>Live</source>
            <translation>实时</translation>
        </message>
        <message>
            <source>Recompute with every edit of the case or the sweep: a coarse grid at once, the full grid when you pause</source>
            <translation>每次编辑工况或扫描设置都重新计算：立即给出粗网格，停顿时再算完整网格</translation>
        </message>
        <message>
            <source>Export CSV…</source>
            <translation>导出 CSV…</translation>
        </message>
        <message>
            <source>Export image…</source>
            <translation>导出图像…</translation>
        </message>
        <message>
            <source>Export sweep as CSV</source>
            <translation>将扫描导出为 CSV</translation>
        </message>
        <message>
            <source>CSV files (*.csv)</source>
            <translation>CSV 文件 (*.csv)</translation>
        </message>
        <message>
            <source>Export plot</source>
            <translation>导出图表</translation>
        </message>
        <message>
            <source>PNG or PDF (*.png *.pdf)</source>
            <translation>PNG 或 PDF (*.png *.pdf)</translation>
        </message>
        <message>
            <source>Sweeping a coarse grid of %1 point(s)…</source>
            <translation>正在扫描 %1 个点的粗网格…</translation>
        </message>
        <message>
            <source>Coarse grid: the full grid follows when you pause.</source>
            <translation>粗网格：停顿后计算完整网格。</translation>
        </message>
        <message>
            <source>Plant: %1</source>
            <translation>对象：%1</translation>
        </message>
        <message>
            <source>design: %1</source>
            <translation>设计：%1</translation>
        </message>
        <message>
            <source>move: %1; shaper: %2</source>
            <translation>运动：%1；整形器：%2</translation>
        </message>
        <message>
            <source>Nothing to export yet: no sweep has finished.</source>
            <translation>尚无可导出的内容：还没有完成的扫描。</translation>
        </message>
        <message>
            <source>design = plant %1</source>
            <translation>设计 = 对象 %1</translation>
        </message>
        <message>
            <source>design %1</source>
            <translation>设计 %1</translation>
        </message>
        <message>
            <source>plant %1</source>
            <translation>对象 %1</translation>
        </message>
        <message>
            <source>plant</source>
            <translation>对象</translation>
        </message>
        <message>
            <source>design = plant</source>
            <translation>设计 = 对象</translation>
        </message>
        <message>
            <source>design</source>
            <translation>设计</translation>
        </message>
        <message>
            <source>Designed sequence</source>
            <translation>设计的序列</translation>
        </message>
        <message>
            <source>%1, designed sequence</source>
            <translation>%1，设计的序列</translation>
        </message>
        <message>
            <source>Sweep</source>
            <translation>扫描</translation>
        </message>
        <message>
            <source>Robust design</source>
            <translation>鲁棒设计</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::SensitivityPlot</name>
        <message>
            <source>ω/ωr = %1, V = %2 %</source>
            <translation>ω/ωr = %1，V = %2 %</translation>
        </message>
        <message>
            <source>Frequency ratio ω / ωr (plant / reference)</source>
            <translation>频率比 ω / ωr（对象 / 参考）</translation>
        </message>
        <message>
            <source>%1 shaper: no period to judge it against</source>
            <translation>%1 整形器：无参考周期可供评估</translation>
        </message>
        <message>
            <source>%1 shaper: sensitivity around T = %2 s</source>
            <translation>%1 整形器：T = %2 s 附近的灵敏度</translation>
        </message>
        <message>
            <source>Sensitivity of the %1 shaper: residual vibration against frequency error</source>
            <translation>%1 整形器的灵敏度：残余振动随频率误差的变化</translation>
        </message>
        <message>
            <source>Frequency ratio ω / ωd (plant / design)</source>
            <translation>频率比 ω / ωd（对象 / 设计）</translation>
        </message>
        <message>
            <source>Residual vibration V [%]</source>
            <translation>残余振动 V [%]</translation>
        </message>
        <message>
            <source>Other shapers</source>
            <translation>其他整形器</translation>
        </message>
        <message>
            <source>Operating point</source>
            <translation>工作点</translation>
        </message>
        <message>
            <source>ω/ωd = %1, V = %2 %</source>
            <translation>ω/ωd = %1，V = %2 %</translation>
        </message>
        <message>
            <source>The plant&apos;s period along the hoist (exact, linearised)</source>
            <translation>起升过程中对象的周期（精确，线性化）</translation>
        </message>
        <message>
            <source>Time along the move [s]</source>
            <translation>运动时间 [s]</translation>
        </message>
        <message>
            <source>Period T [s]</source>
            <translation>周期 T [s]</translation>
        </message>
        <message>
            <source>Rest angle θ1 [°]</source>
            <translation>静止角 θ1 [°]</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::SoftModal</name>
        <message>
            <source>%1 already exists. Replace it?</source>
            <translation>%1 已存在。是否替换？</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::SpeedTraces</name>
        <message>
            <source>v%1 reference</source>
            <translation>v%1 给定</translation>
        </message>
        <message>
            <source>v%1 actual</source>
            <translation>v%1 实际</translation>
        </message>
        <message>
            <source>trolley speed [m/s]</source>
            <translation>小车速度 [m/s]</translation>
        </message>
        <message>
            <source>time into the move [s]</source>
            <translation>运动开始后的时间 [s]</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::SwingPlot</name>
        <message>
            <source>Swing: deviation from equilibrium (θ1d = %1°, θ2d = %2°, θ3d = %3°)</source>
            <translation>摆动：相对平衡位置的偏差（θ1d = %1°，θ2d = %2°，θ3d = %3°）</translation>
        </message>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation>整形后：%1</translation>
        </message>
        <message>
            <source>θ1 − θ1d [°]</source>
            <translation>θ1 − θ1d [°]</translation>
        </message>
        <message>
            <source>θ2 − θ2d [°]</source>
            <translation>θ2 − θ2d [°]</translation>
        </message>
        <message>
            <source>θ3 − θ3d [°]</source>
            <translation>θ3 − θ3d [°]</translation>
        </message>
        <message>
            <source>Time t [s]</source>
            <translation>时间 t [s]</translation>
        </message>
        <message>
            <source>residual swing after %1 s</source>
            <translation>%1 s 之后为残余摆动</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::TensionPlot</name>
        <message numerus="yes">
            <source>Hook loads — ⚠ %n crane(s) above rating × derating</source>
            <translation>
                <numerusform>吊钩载荷 — ⚠ %n 台吊车超过额定载荷 × 折减系数</numerusform>
            </translation>
        </message>
        <message>
            <source>Limit: rating × derating</source>
            <translation>限值：额定载荷 × 折减系数</translation>
        </message>
        <message>
            <source>Above the limit (worst)</source>
            <translation>超限（最严重处）</translation>
        </message>
        <message>
            <source>Measured by the drives</source>
            <translation>驱动器实测</translation>
        </message>
        <message>
            <source>Hook loads — ⚠ a rope goes slack (tension ≤ 0)</source>
            <translation>吊钩载荷 — ⚠ 有绳索松弛（张力 ≤ 0）</translation>
        </message>
        <message>
            <source>Hook loads: rope tensions of crane 1 and crane 2</source>
            <translation>吊钩载荷：吊车 1 与吊车 2 的绳索张力</translation>
        </message>
        <message>
            <source>Unshaped</source>
            <translation>未整形</translation>
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation>整形后：%1</translation>
        </message>
        <message>
            <source>Static load</source>
            <translation>静载荷</translation>
        </message>
        <message>
            <source>T1 [kN]</source>
            <translation>T1 [kN]</translation>
        </message>
        <message>
            <source>T2 [kN]</source>
            <translation>T2 [kN]</translation>
        </message>
        <message>
            <source>Time t [s]</source>
            <translation>时间 t [s]</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::TrolleyPlot</name>
        <message>
            <source>Trolley motion (both trolleys follow the same displacement)</source>
            <translation>小车运动（两台小车按相同位移运动）</translation>
        </message>
        <message>
            <source>Unshaped reference</source>
            <translation>未整形参考轨迹</translation>
        </message>
        <message>
            <source>Shaped: %1</source>
            <translation>整形后：%1</translation>
        </message>
        <message>
            <source>Position x [m]</source>
            <translation>位置 x [m]</translation>
        </message>
        <message>
            <source>Velocity v [m/s]</source>
            <translation>速度 v [m/s]</translation>
        </message>
        <message>
            <source>Acceleration a [m/s²]</source>
            <translation>加速度 a [m/s²]</translation>
        </message>
        <message>
            <source>Time t [s]</source>
            <translation>时间 t [s]</translation>
        </message>
        <message>
            <source>shaped move ends %1 s</source>
            <translation>整形运动于 %1 s 结束</translation>
        </message>
        <message>
            <source>unshaped ends %1 s</source>
            <translation>未整形运动于 %1 s 结束</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::JogPanel</name>
        <message>
            <source>Joystick closed.</source>
            <translation>操纵杆已关闭。</translation>
        </message>
        <message>
            <source>no device given (e.g. /dev/input/event5)</source>
            <translation>未指定设备（例如 /dev/input/event5）</translation>
        </message>
        <message>
            <source>Joystick %1 open: jogs while its trigger (dead-man) is held.</source>
            <translation>操纵杆 %1 已打开：按住扳机（使能键）时点动。</translation>
        </message>
        <message>
            <source>Joystick not opened: %1</source>
            <translation>操纵杆未打开：%1</translation>
        </message>
        <message>
            <source>Joystick lost: shaped stop of both trolleys.</source>
            <translation>操纵杆丢失：两台小车整形停止。</translation>
        </message>
        <message>
            <source>Will stop at x1 = %1 m, x2 = %2 m</source>
            <translation>将停在 x1 = %1 m，x2 = %2 m</translation>
        </message>
        <message>
            <source>held at travel limit</source>
            <translation>受行程限位约束</translation>
        </message>
        <message>
            <source>Jogging at %1 % of the jog speed</source>
            <translation>以点动速度的 %1 % 点动</translation>
        </message>
        <message>
            <source>Hold ◀ / ▶ or the Left / Right arrow keys to jog both trolleys; let go for a shaped stop.</source>
            <translation>按住 ◀ / ▶ 或左 / 右方向键点动两台小车；松开即整形停止。</translation>
        </message>
        <message>
            <source>Jog locked: %1</source>
            <translation>点动已锁定：%1</translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation>已锁定：%1</translation>
        </message>
        <message>
            <source>Hold to jog both trolleys towards travel min</source>
            <translation>按住使两台小车向行程最小端点动</translation>
        </message>
        <message>
            <source>Hold to jog both trolleys towards travel max</source>
            <translation>按住使两台小车向行程最大端点动</translation>
        </message>
        <message>
            <source>Jog (hold to run)</source>
            <translation>点动（按住运行）</translation>
        </message>
        <message>
            <source>Speed</source>
            <translation>速度</translation>
        </message>
        <message>
            <source>Jog speed, a fraction of the drives&apos; jog speed limit (also the joystick&apos;s full deflection)</source>
            <translation>点动速度，驱动器点动速度限值的比例（也是操纵杆满偏时的速度）</translation>
        </message>
        <message>
            <source>Joystick</source>
            <translation>操纵杆</translation>
        </message>
        <message>
            <source>/dev/input/eventN (off)</source>
            <translation>/dev/input/eventN（关闭）</translation>
        </message>
        <message>
            <source>Use joystick</source>
            <translation>使用操纵杆</translation>
        </message>
        <message>
            <source>Proportional jog from a Linux evdev joystick: X axis, trigger as dead-man</source>
            <translation>来自 Linux evdev 操纵杆的比例点动：X 轴，扳机为使能键</translation>
        </message>
        <message>
            <source>⚠ Jog refused: %1.</source>
            <translation>⚠ 点动被拒绝：%1。</translation>
        </message>
        <message>
            <source>crane 2&apos;s hook</source>
            <translation>2 号起重机的吊钩</translation>
        </message>
        <message>
            <source>crane 1&apos;s hook</source>
            <translation>1 号起重机的吊钩</translation>
        </message>
        <message>
            <source>both hooks</source>
            <translation>两个吊钩</translation>
        </message>
        <message>
            <source>Raising %1 at %2 % of the hoist jog speed</source>
            <translation>以起升点动速度的 %2 % 提升%1</translation>
        </message>
        <message>
            <source>Lowering %1 at %2 % of the hoist jog speed</source>
            <translation>以起升点动速度的 %2 % 下降%1</translation>
        </message>
        <message>
            <source>Hold to raise the chosen hooks (the ropes shorten)</source>
            <translation>按住提升所选吊钩（钢丝绳缩短）</translation>
        </message>
        <message>
            <source>Hold to lower the chosen hooks (the ropes pay out)</source>
            <translation>按住下降所选吊钩（钢丝绳放出）</translation>
        </message>
        <message>
            <source>Hooks of</source>
            <translation>吊钩：</translation>
        </message>
        <message>
            <source>both cranes</source>
            <translation>两台起重机</translation>
        </message>
        <message>
            <source>crane 1 only</source>
            <translation>仅 1 号起重机</translation>
        </message>
        <message>
            <source>crane 2 only</source>
            <translation>仅 2 号起重机</translation>
        </message>
        <message>
            <source>Which hooks ▲ / ▼ move</source>
            <translation>▲ / ▼ 移动哪些吊钩</translation>
        </message>
        <message>
            <source>Hold ▲ / ▼ or PgUp / PgDn to raise / lower both hooks (Shift: crane 1&apos;s only, Ctrl: crane 2&apos;s only); one hook alone is shaped, as it swings the load.</source>
            <translation>按住 ▲ / ▼ 或 PgUp / PgDn 提升 / 下降两个吊钩（Shift：仅 1 号起重机，Ctrl：仅 2 号起重机）；单独移动一个吊钩时经过整形，因为这会使负载摆动。</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::TargetPanel</name>
        <message>
            <source>Go to target refused: the typed target is not applied yet (Enter applies it).</source>
            <translation>前往目标被拒绝：输入的目标尚未生效（按回车生效）。</translation>
        </message>
        <message>
            <source>no target at this spacing</source>
            <translation>此间距下没有可用目标</translation>
        </message>
        <message>
            <source>no case yet: a valid preview provides one</source>
            <translation>尚无工况：有效的预览会提供</translation>
        </message>
        <message>
            <source>no run yet in this session</source>
            <translation>本次会话尚无运行</translation>
        </message>
        <message>
            <source>trolley 1 has no swing sensor</source>
            <translation>小车 1 没有摆角传感器</translation>
        </message>
        <message>
            <source>no swing readings yet</source>
            <translation>尚无摆角读数</translation>
        </message>
        <message>
            <source>Go to target refused: %1.</source>
            <translation>前往目标被拒绝：%1。</translation>
        </message>
        <message>
            <source>Return to start refused: %1.</source>
            <translation>返回起点被拒绝：%1。</translation>
        </message>
        <message>
            <source>Settle: measured swing %1° (fit RMS %2°), move %3 m in %4 s after %5 s, predicted residual &lt; %6° (the fit&apos;s resolution; the model&apos;s errors not included)</source>
            <translation>消摆：测得摆动 %1°（拟合均方根 %2°），在 %5 s 后于 %4 s 内移动 %3 m，预测残余摆动 &lt; %6°（仅为拟合分辨率，未计入模型误差）</translation>
        </message>
        <message>
            <source>Settle refused: %1.</source>
            <translation>消摆被拒绝：%1。</translation>
        </message>
        <message>
            <source>Trolley 1 targets %1 … %2 m keep both trolleys inside their travel at %3 m spacing.</source>
            <translation>小车 1 目标 %1 … %2 m 可使两台小车在间距 %3 m 时均处于行程之内。</translation>
        </message>
        <message>
            <source>No trolley 1 target keeps both trolleys inside their travel at %1 m spacing.</source>
            <translation>在间距 %1 m 时，没有小车 1 目标能使两台小车均处于行程之内。</translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation>已锁定：%1</translation>
        </message>
        <message>
            <source>Targets and settle</source>
            <translation>目标与消摆</translation>
        </message>
        <message>
            <source>Target x1</source>
            <translation>目标 x1</translation>
        </message>
        <message>
            <source>Plan a move that cancels the swing trolley 1&apos;s sensor measures, from the readings while standing, as the next motion (re-timed to the latest readings when Start sends it)</source>
            <translation>根据静止时的读数规划一个抵消小车 1 传感器测得摆动的运动，作为下一个运动（“开始运动”发送时按最新读数重新定时）</translation>
        </message>
        <message>
            <source>Plan a shaped move of both trolleys to this target, from where they stand, as the next motion: the Move panel shows it, Start runs it</source>
            <translation>从两台小车当前位置规划一个整形运动到此目标，作为下一个运动：运动面板显示它，“开始运动”执行它</translation>
        </message>
        <message>
            <source>Plan go to target</source>
            <translation>规划前往目标</translation>
        </message>
        <message>
            <source>Plan return to start</source>
            <translation>规划返回起点</translation>
        </message>
        <message>
            <source>Plan return to start (x1 = %1 m)</source>
            <translation>规划返回起点（x1 = %1 m）</translation>
        </message>
        <message>
            <source>Plan settle</source>
            <translation>规划消摆</translation>
        </message>
        <message>
            <source>Plan the move back to where the last run of this session began as the next motion</source>
            <translation>规划回到本次会话上一次运行起点的运动，作为下一个运动</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::RunHistoryPanel</name>
        <message>
            <source>Residual swing predicted %1, measured %2.</source>
            <translation>残余摆动：预测 %1，实测 %2。</translation>
        </message>
        <message>
            <source>No run logs in %1 yet: every move writes one.</source>
            <translation>%1 中还没有运行日志：每次运动都会写入一份。</translation>
        </message>
        <message>
            <source>Replaying %1 against the model…</source>
            <translation>正在按模型回放 %1…</translation>
        </message>
        <message>
            <source>%1 cannot be replayed: %2</source>
            <translation>%1 无法回放：%2</translation>
        </message>
        <message>
            <source>%1 replayed against the model: measured θ1 differs from the model&apos;s by %2° RMS, %3° at most.</source>
            <translation>%1 已按模型回放：实测 θ1 与模型相差 %2°（均方根），最大 %3°。</translation>
        </message>
        <message>
            <source>(No record of its case: the paper&apos;s crane.)</source>
            <translation>（无其工况记录：按论文的吊车。）</translation>
        </message>
        <message>
            <source>Date</source>
            <translation>日期</translation>
        </message>
        <message>
            <source>Case · motion</source>
            <translation>工况 · 运动</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>Measured residual</source>
            <translation>实测残余摆动</translation>
        </message>
        <message>
            <source>Refresh</source>
            <translation>刷新</translation>
        </message>
        <message>
            <source>Replay against the model</source>
            <translation>按模型回放</translation>
        </message>
        <message>
            <source>θ1 model (replayed)</source>
            <translation>θ1 模型（回放）</translation>
        </message>
        <message>
            <source>θ1 measured</source>
            <translation>θ1 实测</translation>
        </message>
        <message>
            <source>time [s]</source>
            <translation>时间 [s]</translation>
        </message>
        <message>
            <source>θ1 [deg]</source>
            <translation>θ1 [deg]</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::CommissioningBox</name>
        <message>
            <source>off</source>
            <translation>关</translation>
        </message>
        <message>
            <source>Commissioning mode</source>
            <translation>调试模式</translation>
        </message>
        <message>
            <source>Enter commissioning mode? The drive limits, the swing limits and the cranes&apos; rated loads become editable while the drives are disconnected. Each change is recorded with its old and new value and the time, for the commissioning record.</source>
            <translation>进入调试模式？在驱动器断开连接时，可编辑驱动器限值、摆角限值和起重机额定载荷。每项更改都会连同原值、新值和时间一起记录，写入调试记录。</translation>
        </message>
        <message>
            <source>Commissioning mode entered: limits and rated loads are editable.</source>
            <translation>已进入调试模式：限值和额定载荷可编辑。</translation>
        </message>
        <message numerus="yes">
            <source>Commissioning mode left: limits and rated loads are locked (%n change(s) recorded).</source>
            <translation>
                <numerusform>已退出调试模式：限值和额定载荷已锁定（已记录 %n 项更改）。</numerusform>
            </translation>
        </message>
        <message>
            <source>Commissioning: %1 changed from %2 to %3.</source>
            <translation>调试：%1 由 %2 改为 %3。</translation>
        </message>
        <message>
            <source>Leave commissioning mode</source>
            <translation>退出调试模式</translation>
        </message>
        <message>
            <source>Enter commissioning mode…</source>
            <translation>进入调试模式…</translation>
        </message>
        <message>
            <source>Not while the drives are armed or moving.</source>
            <translation>驱动器使能或运动时不可进入。</translation>
        </message>
        <message>
            <source>Limits locked: the drive limits, the swing limits and the cranes&apos; rated loads are changed only in commissioning mode.</source>
            <translation>限值已锁定：驱动器限值、摆角限值和起重机额定载荷只能在调试模式中更改。</translation>
        </message>
        <message>
            <source>Commissioning mode: the limits and rated loads are editable; each change is recorded for the commissioning record (Calibrate → Save commissioning record…).</source>
            <translation>调试模式：限值和额定载荷可编辑；每项更改都会记录到调试记录中（标定 → 保存调试记录…）。</translation>
        </message>
        <message>
            <source>Commissioning mode: disconnect the drives to edit the limits and rated loads.</source>
            <translation>调试模式：断开驱动器后才能编辑限值和额定载荷。</translation>
        </message>
        <message numerus="yes">
            <source>%n change(s) recorded:</source>
            <translation>
                <numerusform>已记录 %n 项更改：</numerusform>
            </translation>
        </message>
        <message>
            <source>Commissioning</source>
            <translation>调试</translation>
        </message>
    </context>
    <context>
        <name>dualcrane::CalibrationVerification</name>
        <message>
            <source>no calibration applied yet</source>
            <translation>尚未应用标定结果</translation>
        </message>
        <message>
            <source>a verification move is planned or running</source>
            <translation>已规划或正在运行一次验证运动</translation>
        </message>
        <message>
            <source>the drives must be armed (%1)</source>
            <translation>驱动器必须已使能（%1）</translation>
        </message>
        <message>
            <source>watching the load&apos;s swing for a period first</source>
            <translation>先观察负载摆动一个周期</translation>
        </message>
        <message>
            <source>the load swings %1° and rests only below %2°: settle it first</source>
            <translation>负载摆动 %1°，低于 %2° 才算静止：请先消摆</translation>
        </message>
        <message>
            <source>Verification move (old config)</source>
            <translation>验证运动（原配置）</translation>
        </message>
        <message>
            <source>Verification move (calibrated config)</source>
            <translation>验证运动（标定后配置）</translation>
        </message>
        <message>
            <source>%1 not planned: %2.</source>
            <translation>%1 未规划：%2。</translation>
        </message>
        <message>
            <source>Planning the %1…</source>
            <translation>正在规划%1…</translation>
        </message>
        <message>
            <source>%1 not planned: %2</source>
            <translation>%1 未规划：%2</translation>
        </message>
        <message>
            <source>%1 planned: %2 m with %3, then held %4 s. Review it in the Move panel and press Start.</source>
            <translation>%1 已规划：%2 m，使用 %3，之后保持 %4 s。请在运动面板中检查后按“开始”。</translation>
        </message>
        <message>
            <source>Calibration: %1</source>
            <translation>标定：%1</translation>
        </message>
        <message>
            <source>%1 running; its residual swing is measured over the hold…</source>
            <translation>%1 运行中；在保持期间测量其残余摆动…</translation>
        </message>
        <message>
            <source>The %1 was not run: another motion was chosen.</source>
            <translation>%1 未运行：已选择了其他运动。</translation>
        </message>
        <message>
            <source>did not complete (%1)</source>
            <translation>未完成（%1）</translation>
        </message>
        <message>
            <source>no residual swing measured over the hold</source>
            <translation>保持期间未测得残余摆动</translation>
        </message>
        <message>
            <source>%1 not measured: %2.</source>
            <translation>%1 未测得：%2。</translation>
        </message>
        <message>
            <source>%1: residual swing %2°.</source>
            <translation>%1：残余摆动 %2°。</translation>
        </message>
        <message>
            <source>Verify again</source>
            <translation>重新验证</translation>
        </message>
        <message>
            <source>Plans the move as the console&apos;s next motion; Start runs it</source>
            <translation>将该运动规划为控制台的下一个运动；按“开始”运行</translation>
        </message>
        <message>
            <source>Locked: %1</source>
            <translation>已锁定：%1</translation>
        </message>
        <message>
            <source>Next: %1 — %2.</source>
            <translation>下一步：%1 — %2。</translation>
        </message>
        <message>
            <source>not measured: %1</source>
            <translation>未测得：%1</translation>
        </message>
        <message>
            <source>Shaper</source>
            <translation>整形器</translation>
        </message>
        <message>
            <source>Residual swing</source>
            <translation>残余摆动</translation>
        </message>
        <message>
            <source>Peak swing</source>
            <translation>最大摆动</translation>
        </message>
        <message>
            <source>Old config</source>
            <translation>原配置</translation>
        </message>
        <message>
            <source>Calibrated</source>
            <translation>标定后</translation>
        </message>
        <message>
            <source>Verification</source>
            <translation>验证</translation>
        </message>
        <message>
            <source>Settle the load</source>
            <translation>消除负载摆动</translation>
        </message>
        <message>
            <source>The console&apos;s settle as the next motion (Start runs it): a verification move starts from a load at rest</source>
            <translation>将控制台的消摆运动设为下一个运动（按“开始”运行）：验证运动须从静止的负载开始</translation>
        </message>
        <message>
            <source>The case&apos;s move with the old config, then the same move with the calibrated one, each from a load at rest and held %1 s so its residual swing is measured: the commissioning record&apos;s before and after.</source>
            <translation>先用原配置运行工况的运动，再用标定后的配置运行同一运动，每次都从静止的负载开始并保持 %1 s 以测量残余摆动：即调试记录中的“之前”和“之后”。</translation>
        </message>
        <message>
            <source>Plan: old config</source>
            <translation>规划：原配置</translation>
        </message>
        <message>
            <source>Plan: calibrated config</source>
            <translation>规划：标定后配置</translation>
        </message>
        <message>
            <source>Run logs:</source>
            <translation>运行日志：</translation>
        </message>
    </context>
</TS>
