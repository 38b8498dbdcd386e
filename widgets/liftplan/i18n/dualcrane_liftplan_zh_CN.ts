<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>LiftPlan</name>
    <message>
        <source>Tandem lift plan</source>
        <translation>双机抬吊计划</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>软件</translation>
    </message>
    <message>
        <source>Commit</source>
        <translation>提交</translation>
    </message>
    <message>
        <source>Config file</source>
        <translation>配置文件</translation>
    </message>
    <message>
        <source>Config SHA-256</source>
        <translation>配置 SHA-256</translation>
    </message>
    <message>
        <source>Drives file</source>
        <translation>驱动器文件</translation>
    </message>
    <message>
        <source>Drives SHA-256</source>
        <translation>驱动器文件 SHA-256</translation>
    </message>
    <message>
        <source>none given</source>
        <translation>未提供</translation>
    </message>
    <message>
        <source>Identity</source>
        <translation>标识</translation>
    </message>
    <message>
        <source>trapezoid</source>
        <translation>梯形曲线</translation>
    </message>
    <message>
        <source>S-curve</source>
        <translation>S 形曲线</translation>
    </message>
    <message>
        <source>exponential</source>
        <translation>指数曲线</translation>
    </message>
    <message>
        <source>Payload mass m</source>
        <translation>负载质量 m</translation>
    </message>
    <message>
        <source>Centre of mass below the attachments b</source>
        <translation>质心距吊点连线 b</translation>
    </message>
    <message>
        <source>Payload inertia J</source>
        <translation>负载转动惯量 J</translation>
    </message>
    <message>
        <source>Attachment half-span a</source>
        <translation>吊点半跨距 a</translation>
    </message>
    <message>
        <source>Rope lengths l1, l2</source>
        <translation>绳长 l1、l2</translation>
    </message>
    <message>
        <source>Rope angles at rest θ1, θ2</source>
        <translation>静止时绳索角 θ1、θ2</translation>
    </message>
    <message>
        <source>Payload attitude at rest θ3</source>
        <translation>静止时负载倾角 θ3</translation>
    </message>
    <message>
        <source>Trolley spacing D</source>
        <translation>小车间距 D</translation>
    </message>
    <message>
        <source>Move profile</source>
        <translation>运行曲线</translation>
    </message>
    <message>
        <source>Move distance</source>
        <translation>运行距离</translation>
    </message>
    <message>
        <source>Peak trolley speed</source>
        <translation>小车最大速度</translation>
    </message>
    <message>
        <source>Move duration (shaped)</source>
        <translation>运行时长（整形后）</translation>
    </message>
    <message>
        <source>The lift</source>
        <translation>吊装</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>derating: each crane&apos;s dynamic peak at most its rated load × derating</source>
        <translation>折减：每台吊车的动态峰值不超过其额定载荷 × 折减系数</translation>
    </message>
    <message>
        <source>share + %1 %: each crane&apos;s rated load at least (1 + %2) × its dynamic peak</source>
        <translation>分担 + %1 %：每台吊车的额定载荷至少为 (1 + %2) × 其动态峰值</translation>
    </message>
    <message>
        <source>Crane 1</source>
        <translation>吊车 1</translation>
    </message>
    <message>
        <source>Crane 2</source>
        <translation>吊车 2</translation>
    </message>
    <message>
        <source>Rated load</source>
        <translation>额定载荷</translation>
    </message>
    <message>
        <source>Derating</source>
        <translation>折减系数</translation>
    </message>
    <message>
        <source>Limit (rating × derating)</source>
        <translation>限值（额定载荷 × 折减系数）</translation>
    </message>
    <message>
        <source>Static share</source>
        <translation>静态分担</translation>
    </message>
    <message>
        <source>Dynamic peak</source>
        <translation>动态峰值</translation>
    </message>
    <message>
        <source>Utilisation</source>
        <translation>利用率</translation>
    </message>
    <message>
        <source>Rating the rule needs</source>
        <translation>规则要求的额定载荷</translation>
    </message>
    <message>
        <source>Least hook load (slack rope if ≤ 0)</source>
        <translation>最小吊钩载荷（≤ 0 即松绳）</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>a rope goes slack during the move</source>
        <translation>运行中有绳索松弛</translation>
    </message>
    <message>
        <source>no rope goes slack during the move</source>
        <translation>运行中无绳索松弛</translation>
    </message>
    <message>
        <source>The cranes</source>
        <translation>吊车</translation>
    </message>
    <message>
        <source>Utilisation = dynamic peak ÷ (rated load × derating).</source>
        <translation>利用率 = 动态峰值 ÷（额定载荷 × 折减系数）。</translation>
    </message>
    <message>
        <source>Shaper</source>
        <translation>整形器</translation>
    </message>
    <message>
        <source>Period judged against</source>
        <translation>评判所用周期</translation>
    </message>
    <message>
        <source>Impulses</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <source>Added delay</source>
        <translation>附加延迟</translation>
    </message>
    <message>
        <source>Predicted θ1max</source>
        <translation>预测 θ1max</translation>
    </message>
    <message>
        <source>Predicted θ1res</source>
        <translation>预测 θ1res</translation>
    </message>
    <message>
        <source>Predicted θ3max</source>
        <translation>预测 θ3max</translation>
    </message>
    <message>
        <source>The shaper</source>
        <translation>整形器</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>驱动器</translation>
    </message>
    <message>
        <source>Transport</source>
        <translation>通信方式</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>协议配置</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>行程</translation>
    </message>
    <message>
        <source>Speed, acceleration</source>
        <translation>速度、加速度</translation>
    </message>
    <message>
        <source>Tracking limit</source>
        <translation>跟踪误差限值</translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation>看门狗</translation>
    </message>
    <message>
        <source>The drives</source>
        <translation>驱动器</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <source>quick stop of both drives at once; latched</source>
        <translation>两台驱动器同时快速停止；锁存</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>shaped deceleration of both to rest, then quick stop; latched</source>
        <translation>两台整形减速至静止，然后快速停止；锁存</translation>
    </message>
    <message>
        <source>Hook overload, rope changed</source>
        <translation>吊钩超载、绳长改变</translation>
    </message>
    <message>
        <source>measured hook load over rating × derating, or a measured rope off the plan's: shaped stop</source>
        <translation>实测吊钩载荷超过额定载荷 × 折减系数，或实测绳长偏离计划：整形停止</translation>
    </message>
    <message>
        <source>Fault stops</source>
        <translation>故障停止</translation>
    </message>
    <message>
        <source>drive fault, lost link, tracking, spacing, swing limit, payload tilt: quick stop</source>
        <translation>驱动器故障、链路中断、跟踪、间距、摆动限值、负载倾斜：快速停止</translation>
    </message>
    <message>
        <source>Disarm</source>
        <translation>解除使能</translation>
    </message>
    <message>
        <source>shutdown of both from rest, brakes hold</source>
        <translation>静止时两台关闭，制动器保持</translation>
    </message>
    <message>
        <source>Drive watchdog</source>
        <translation>驱动器看门狗</translation>
    </message>
    <message>
        <source>the drive stops itself when the fieldbus falls silent</source>
        <translation>现场总线无通信时驱动器自行停止</translation>
    </message>
    <message>
        <source>What the drives do</source>
        <translation>驱动器动作</translation>
    </message>
    <message>
        <source>Category</source>
        <translation>类别</translation>
    </message>
    <message>
        <source>The stops</source>
        <translation>停止方式</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>签名</translation>
    </message>
    <message>
        <source>Planned by</source>
        <translation>编制人</translation>
    </message>
    <message>
        <source>Checked by</source>
        <translation>校核人</translation>
    </message>
    <message>
        <source>Lift director</source>
        <translation>吊装总指挥</translation>
    </message>
    <message>
        <source>Sign-off</source>
        <translation>签署</translation>
    </message>
    <message>
        <source>Trolley trajectory</source>
        <translation>小车轨迹</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>shaped</source>
        <translation>整形后</translation>
    </message>
    <message>
        <source>unshaped</source>
        <translation>未整形</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>摆动</translation>
    </message>
    <message>
        <source>Hook loads and limits</source>
        <translation>吊钩载荷与限值</translation>
    </message>
    <message>
        <source>limit, crane 1</source>
        <translation>限值，吊车 1</translation>
    </message>
    <message>
        <source>limit, crane 2</source>
        <translation>限值，吊车 2</translation>
    </message>
    <message>
        <source>Shaper sensitivity</source>
        <translation>整形器灵敏度</translation>
    </message>
    <message>
        <source>frequency ratio ω/ωd</source>
        <translation>频率比 ω/ωd</translation>
    </message>
    <message>
        <source>residual vibration</source>
        <translation>残余振动</translation>
    </message>
    <message>
        <source>Margin rule: %1</source>
        <translation>裕度规则：%1</translation>
    </message>
    <message>
        <source>Slack-rope check: %1</source>
        <translation>松绳校核：%1</translation>
    </message>
    <message>
        <source>Plan verdict: %1</source>
        <translation>计划结论：%1</translation>
    </message>
    <message>
        <source>trolley spacing D [m]</source>
        <translation>小车间距 D [m]</translation>
    </message>
    <message>
        <source>rope length l [m]</source>
        <translation>绳长 l [m]</translation>
    </message>
    <message>
        <source>Box: rope length %1 … %2 m (± %3 %), trolley spacing %4 … %5 m (± %6 m); the shaper as designed for the nominal plant.</source>
        <translation>范围：绳长 %1 … %2 m（± %3 %），小车间距 %4 … %5 m（± %6 m）；整形器按名义对象设计。</translation>
    </message>
    <message>
        <source>Worst θ1res over the box: %1° at l = %2 m, D = %3 m.</source>
        <translation>范围内最大 θ1res：%1°，位于 l = %2 m、D = %3 m。</translation>
    </message>
    <message>
        <source>Largest hook load over the box: %1 at l = %2 m, D = %3 m.</source>
        <translation>范围内最大吊钩载荷：%1，位于 l = %2 m、D = %3 m。</translation>
    </message>
    <message>
        <source>Robustness map: θ1res [°]</source>
        <translation>鲁棒性图：θ1res [°]</translation>
    </message>
    <message>
        <source>Commissioning record</source>
        <translation>调试记录</translation>
    </message>
    <message>
        <source>Crane</source>
        <translation>吊车</translation>
    </message>
    <message>
        <source>not named</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>unshaped trapezoid</source>
        <translation>未整形梯形曲线</translation>
    </message>
    <message>
        <source>Free swing recorded</source>
        <translation>记录的自由摆动时长</translation>
    </message>
    <message>
        <source>Run log</source>
        <translation>运行日志</translation>
    </message>
    <message>
        <source>Test move</source>
        <translation>试验运行</translation>
    </message>
    <message>
        <source>Period (damped)</source>
        <translation>周期（有阻尼）</translation>
    </message>
    <message>
        <source>Natural period</source>
        <translation>固有周期</translation>
    </message>
    <message>
        <source>Damping ratio ζ</source>
        <translation>阻尼比 ζ</translation>
    </message>
    <message>
        <source>Rope length</source>
        <translation>绳长</translation>
    </message>
    <message>
        <source>config: %1 m</source>
        <translation>配置：%1 m</translation>
    </message>
    <message>
        <source>Amplitude at the window&apos;s start</source>
        <translation>窗口起点振幅</translation>
    </message>
    <message>
        <source>Fit RMS</source>
        <translation>拟合均方根误差</translation>
    </message>
    <message>
        <source>Window, readings</source>
        <translation>窗口、读数</translation>
    </message>
    <message>
        <source>The identified swing</source>
        <translation>辨识的摆动</translation>
    </message>
    <message>
        <source>± one standard error; the rope length is the one whose natural period is the identified one, the config&apos;s other geometry kept.</source>
        <translation>± 一个标准误差；绳长为固有周期等于辨识周期的绳长，配置的其他几何参数不变。</translation>
    </message>
    <message>
        <source>no shaper could be evaluated</source>
        <translation>没有可评估的整形器</translation>
    </message>
    <message>
        <source>%1: the shortest delay whose worst case is within %2</source>
        <translation>%1：最坏情况在 %2 以内的最短延迟</translation>
    </message>
    <message>
        <source>%1: none keeps the worst case within %2; this one leaves the least</source>
        <translation>%1：没有整形器能使最坏情况在 %2 以内；此整形器残余最小</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>残余摆动</translation>
    </message>
    <message>
        <source>Worst case</source>
        <translation>最坏情况</translation>
    </message>
    <message>
        <source>Shapers on the identified plant</source>
        <translation>辨识对象上的整形器</translation>
    </message>
    <message>
        <source>The config&apos;s move on the identified plant (period %1 s); worst case over %2 … %3 s.</source>
        <translation>配置的运行在辨识对象上（周期 %1 s）；最坏情况取 %2 … %3 s 范围。</translation>
    </message>
    <message>
        <source>Recommendation</source>
        <translation>推荐</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>字段</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>原值</translation>
    </message>
    <message>
        <source>New</source>
        <translation>新值</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>The calibrated config was not written.</source>
        <translation>未写出标定后的配置。</translation>
    </message>
    <message>
        <source>Written to %1.</source>
        <translation>已写入 %1。</translation>
    </message>
    <message>
        <source>Applied (old → new)</source>
        <translation>已应用（原值 → 新值）</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>验证</translation>
    </message>
    <message>
        <source>The verification moves were not run.</source>
        <translation>未进行验证运行。</translation>
    </message>
    <message>
        <source>Before (config as given)</source>
        <translation>标定前（原配置）</translation>
    </message>
    <message>
        <source>After (calibrated)</source>
        <translation>标定后</translation>
    </message>
    <message>
        <source>Measured residual swing</source>
        <translation>实测残余摆动</translation>
    </message>
    <message>
        <source>Measured peak swing</source>
        <translation>实测最大摆动</translation>
    </message>
    <message>
        <source>The config&apos;s move (%1 m), each time from rest, then %2 s held still: the residual is the free swing&apos;s amplitude fitted over that hold.</source>
        <translation>配置的运行（%1 m），每次均从静止开始，之后保持静止 %2 s：残余摆动为在此保持时间内拟合的自由摆动振幅。</translation>
    </message>
    <message>
        <source>Commissioned by</source>
        <translation>调试人</translation>
    </message>
    <message>
        <source>Accepted by</source>
        <translation>验收人</translation>
    </message>
    <message>
        <source>time after the test move [s]</source>
        <translation>试验运行后的时间 [s]</translation>
    </message>
    <message>
        <source>Free swing: measured and fitted</source>
        <translation>自由摆动：实测与拟合</translation>
    </message>
    <message>
        <source>measured θ1</source>
        <translation>实测 θ1</translation>
    </message>
    <message>
        <source>fitted</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>Residuals (measured − fitted)</source>
        <translation>残差（实测 − 拟合）</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Limits changed in commissioning mode</source>
        <translation>调试模式中更改的限值</translation>
    </message>
    <message>
        <source>No limit or rating was changed.</source>
        <translation>未更改任何限值或额定载荷。</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>时间（UTC）</translation>
    </message>
    <message>
        <source>— : not set (a crane unrated, a supervision off).</source>
        <translation>—：未设置（起重机未定额，或监控关闭）。</translation>
    </message>
</context>
</TS>
