<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20 12:27:29.032737 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/replay_n2vtccv5/generated/gen_grid/gen_grid.net.xml"/>
    <output-trip-file value="/tmp/replay_n2vtccv5/generated/gen_grid/gen_grid.trips.xml"/>
    <fringe-factor value="10"/>
    <min-distance value="100.0"/>
    <period value="3.0"/>
</configuration>
-->

<!-- generated on 2026-12-20T12:27:28.996444+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/replay_n2vtccv5/generated/gen_grid/gen_grid.net.xml"/>
        <route-files value="/tmp/replay_n2vtccv5/generated/gen_grid/gen_grid.trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1" depart="3.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2" depart="6.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="3" depart="9.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="4" depart="12.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="5" depart="15.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="6" depart="18.00">
        <route edges="A1A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="7" depart="21.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="8" depart="24.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="9" depart="27.00">
        <route edges="top0A2 A2A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="10" depart="30.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="11" depart="33.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="12" depart="36.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="13" depart="39.00">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="14" depart="42.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="15" depart="45.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="16" depart="48.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="17" depart="51.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="18" depart="54.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="19" depart="57.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="20" depart="60.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="21" depart="63.00">
        <route edges="B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="22" depart="66.00">
        <route edges="B2A2 A2left2"/>
    </vehicle>
    <vehicle id="23" depart="69.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="24" depart="72.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="25" depart="75.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="26" depart="78.00">
        <route edges="right0C0 C0B0"/>
    </vehicle>
    <vehicle id="27" depart="81.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="28" depart="84.00">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="29" depart="87.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="30" depart="90.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="31" depart="93.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="32" depart="96.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="33" depart="99.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="34" depart="102.00">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="35" depart="105.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="36" depart="108.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="37" depart="111.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="38" depart="114.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="39" depart="117.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="40" depart="120.00">
        <route edges="top2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="41" depart="123.00">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="42" depart="126.00">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="43" depart="129.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="44" depart="132.00">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="45" depart="135.00">
        <route edges="top2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="46" depart="138.00">
        <route edges="top2C2 C2C1"/>
    </vehicle>
    <vehicle id="47" depart="141.00">
        <route edges="A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="48" depart="144.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="49" depart="147.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="50" depart="150.00">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="51" depart="153.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="52" depart="156.00">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="53" depart="159.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="54" depart="162.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="55" depart="165.00">
        <route edges="right0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="56" depart="168.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="57" depart="171.00">
        <route edges="right2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="58" depart="174.00">
        <route edges="A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="59" depart="177.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="60" depart="180.00">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="61" depart="183.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="62" depart="186.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="63" depart="189.00">
        <route edges="B1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="64" depart="192.00">
        <route edges="B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="65" depart="195.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="66" depart="198.00">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="67" depart="201.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="68" depart="204.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="69" depart="207.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="70" depart="210.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="71" depart="213.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="72" depart="216.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="73" depart="219.00">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="74" depart="222.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="75" depart="225.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="76" depart="228.00">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="77" depart="231.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="78" depart="234.00">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="79" depart="237.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="80" depart="240.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="81" depart="243.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="82" depart="246.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="83" depart="249.00">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="84" depart="252.00">
        <route edges="B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="85" depart="255.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="86" depart="258.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="87" depart="261.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="88" depart="264.00">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="89" depart="267.00">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="90" depart="270.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="91" depart="273.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="92" depart="276.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="93" depart="279.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="94" depart="282.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="95" depart="285.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="96" depart="288.00">
        <route edges="top2C2 C2right2"/>
    </vehicle>
    <vehicle id="97" depart="291.00">
        <route edges="top0A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="98" depart="294.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="99" depart="297.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="100" depart="300.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="101" depart="303.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="102" depart="306.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="103" depart="309.00">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="104" depart="312.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="105" depart="315.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="106" depart="318.00">
        <route edges="B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="107" depart="321.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="108" depart="324.00">
        <route edges="C2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="109" depart="327.00">
        <route edges="B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="110" depart="330.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="111" depart="333.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="112" depart="336.00">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="113" depart="339.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="114" depart="342.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="115" depart="345.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="116" depart="348.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="117" depart="351.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="118" depart="354.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="119" depart="357.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="120" depart="360.00">
        <route edges="B1A1 A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="121" depart="363.00">
        <route edges="B1A1 A1left1"/>
    </vehicle>
    <vehicle id="122" depart="366.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="123" depart="369.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="124" depart="372.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="125" depart="375.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="126" depart="378.00">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="127" depart="381.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="128" depart="384.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="129" depart="387.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="130" depart="390.00">
        <route edges="C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="131" depart="393.00">
        <route edges="B2B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="132" depart="396.00">
        <route edges="bottom1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="133" depart="399.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="134" depart="402.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="135" depart="405.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="136" depart="408.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="137" depart="411.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="138" depart="414.00">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="139" depart="417.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="140" depart="420.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="141" depart="423.00">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="142" depart="426.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="143" depart="429.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="144" depart="432.00">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="145" depart="435.00">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="146" depart="438.00">
        <route edges="top0A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="147" depart="441.00">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="148" depart="444.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="149" depart="447.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="150" depart="450.00">
        <route edges="C2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="151" depart="453.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="152" depart="456.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="153" depart="459.00">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="154" depart="462.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="155" depart="465.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="156" depart="468.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="157" depart="471.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="158" depart="474.00">
        <route edges="top1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="159" depart="477.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="160" depart="480.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="161" depart="483.00">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="162" depart="486.00">
        <route edges="A1A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="163" depart="489.00">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="164" depart="492.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="165" depart="495.00">
        <route edges="right0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="166" depart="498.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="167" depart="501.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="168" depart="504.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="169" depart="507.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="170" depart="510.00">
        <route edges="B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="171" depart="513.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="172" depart="516.00">
        <route edges="right0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="173" depart="519.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="174" depart="522.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="175" depart="525.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="176" depart="528.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="177" depart="531.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="178" depart="534.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="179" depart="537.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="180" depart="540.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="181" depart="543.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="182" depart="546.00">
        <route edges="bottom2C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="183" depart="549.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="184" depart="552.00">
        <route edges="C0C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="185" depart="555.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="186" depart="558.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="187" depart="561.00">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="188" depart="564.00">
        <route edges="A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="189" depart="567.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="190" depart="570.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="191" depart="573.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="192" depart="576.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="193" depart="579.00">
        <route edges="top0A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="194" depart="582.00">
        <route edges="B1B2 B2A2"/>
    </vehicle>
    <vehicle id="195" depart="585.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="196" depart="588.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="197" depart="591.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="198" depart="594.00">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="199" depart="597.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="200" depart="600.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="201" depart="603.00">
        <route edges="left1A1 A1A2 A2A1"/>
    </vehicle>
    <vehicle id="202" depart="606.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="203" depart="609.00">
        <route edges="right2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="204" depart="612.00">
        <route edges="B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="205" depart="615.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="206" depart="618.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="207" depart="621.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="208" depart="624.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="209" depart="627.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="210" depart="630.00">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="211" depart="633.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="212" depart="636.00">
        <route edges="right1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="213" depart="639.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="214" depart="642.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="215" depart="645.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="216" depart="648.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="217" depart="651.00">
        <route edges="right2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="218" depart="654.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="219" depart="657.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="220" depart="660.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="221" depart="663.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="222" depart="666.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="223" depart="669.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="224" depart="672.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="225" depart="675.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="226" depart="678.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="227" depart="681.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="228" depart="684.00">
        <route edges="left0A0 A0A1"/>
    </vehicle>
    <vehicle id="229" depart="687.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="230" depart="690.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="231" depart="693.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="232" depart="696.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="233" depart="699.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="234" depart="702.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="235" depart="705.00">
        <route edges="left0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="236" depart="708.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="237" depart="711.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="238" depart="714.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="239" depart="717.00">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="240" depart="720.00">
        <route edges="C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="241" depart="723.00">
        <route edges="B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="242" depart="726.00">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="243" depart="729.00">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="244" depart="732.00">
        <route edges="right2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="245" depart="735.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="246" depart="738.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="247" depart="741.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="248" depart="744.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="249" depart="747.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="250" depart="750.00">
        <route edges="A1A0 A0left0"/>
    </vehicle>
    <vehicle id="251" depart="753.00">
        <route edges="C0C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="252" depart="756.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="253" depart="759.00">
        <route edges="right1C1 C1C0"/>
    </vehicle>
    <vehicle id="254" depart="762.00">
        <route edges="bottom0A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="255" depart="765.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="256" depart="768.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="257" depart="771.00">
        <route edges="B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="258" depart="774.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="259" depart="777.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="260" depart="780.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="261" depart="783.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="262" depart="786.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="263" depart="789.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="264" depart="792.00">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="265" depart="795.00">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="266" depart="798.00">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="267" depart="801.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="268" depart="804.00">
        <route edges="B2B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="269" depart="807.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="270" depart="810.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="271" depart="813.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="272" depart="816.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="273" depart="819.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="274" depart="822.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="275" depart="825.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="276" depart="828.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="277" depart="831.00">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="278" depart="834.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="279" depart="837.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="280" depart="840.00">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="281" depart="843.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="282" depart="846.00">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="283" depart="849.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="284" depart="852.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="285" depart="855.00">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="286" depart="858.00">
        <route edges="left1A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="287" depart="861.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="288" depart="864.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="289" depart="867.00">
        <route edges="B1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="290" depart="870.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="291" depart="873.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="292" depart="876.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="293" depart="879.00">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="294" depart="882.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="295" depart="885.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="296" depart="888.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="297" depart="891.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="298" depart="894.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="299" depart="897.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="300" depart="900.00">
        <route edges="top2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="301" depart="903.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="302" depart="906.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="303" depart="909.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="304" depart="912.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="305" depart="915.00">
        <route edges="top1B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="306" depart="918.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="307" depart="921.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="308" depart="924.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="309" depart="927.00">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="310" depart="930.00">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="311" depart="933.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="312" depart="936.00">
        <route edges="right2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="313" depart="939.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="314" depart="942.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="315" depart="945.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="316" depart="948.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="317" depart="951.00">
        <route edges="right0C0 C0B0"/>
    </vehicle>
    <vehicle id="318" depart="954.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="319" depart="957.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="320" depart="960.00">
        <route edges="right1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="321" depart="963.00">
        <route edges="A0A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="322" depart="966.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="323" depart="969.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="324" depart="972.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="325" depart="975.00">
        <route edges="right1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="326" depart="978.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="327" depart="981.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="328" depart="984.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="329" depart="987.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="330" depart="990.00">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="331" depart="993.00">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="332" depart="996.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="333" depart="999.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="334" depart="1002.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="335" depart="1005.00">
        <route edges="top2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="336" depart="1008.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="337" depart="1011.00">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="338" depart="1014.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="339" depart="1017.00">
        <route edges="B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="340" depart="1020.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="341" depart="1023.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="342" depart="1026.00">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="343" depart="1029.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="344" depart="1032.00">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="345" depart="1035.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="346" depart="1038.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="347" depart="1041.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="348" depart="1044.00">
        <route edges="right1C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="349" depart="1047.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="350" depart="1050.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="351" depart="1053.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="352" depart="1056.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="353" depart="1059.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="354" depart="1062.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="355" depart="1065.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="356" depart="1068.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="357" depart="1071.00">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="358" depart="1074.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="359" depart="1077.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="360" depart="1080.00">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="361" depart="1083.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="362" depart="1086.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="363" depart="1089.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="364" depart="1092.00">
        <route edges="C2B2 B2top1"/>
    </vehicle>
    <vehicle id="365" depart="1095.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="366" depart="1098.00">
        <route edges="top2C2 C2right2"/>
    </vehicle>
    <vehicle id="367" depart="1101.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="368" depart="1104.00">
        <route edges="top0A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="369" depart="1107.00">
        <route edges="right1C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="370" depart="1110.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="371" depart="1113.00">
        <route edges="top2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="372" depart="1116.00">
        <route edges="left2A2 A2top0"/>
    </vehicle>
    <vehicle id="373" depart="1119.00">
        <route edges="top1B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="374" depart="1122.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="375" depart="1125.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="376" depart="1128.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="377" depart="1131.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="378" depart="1134.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="379" depart="1137.00">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="380" depart="1140.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="381" depart="1143.00">
        <route edges="left2A2 A2top0"/>
    </vehicle>
    <vehicle id="382" depart="1146.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="383" depart="1149.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="384" depart="1152.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="385" depart="1155.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="386" depart="1158.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="387" depart="1161.00">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="388" depart="1164.00">
        <route edges="top2C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="389" depart="1167.00">
        <route edges="A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="390" depart="1170.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="391" depart="1173.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="392" depart="1176.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="393" depart="1179.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="394" depart="1182.00">
        <route edges="right1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="395" depart="1185.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="396" depart="1188.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="397" depart="1191.00">
        <route edges="right0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="398" depart="1194.00">
        <route edges="top0A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="399" depart="1197.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="400" depart="1200.00">
        <route edges="right1C1 C1B1"/>
    </vehicle>
    <vehicle id="401" depart="1203.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="402" depart="1206.00">
        <route edges="B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="403" depart="1209.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="404" depart="1212.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="405" depart="1215.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="406" depart="1218.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="407" depart="1221.00">
        <route edges="right1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="408" depart="1224.00">
        <route edges="A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="409" depart="1227.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="410" depart="1230.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="411" depart="1233.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="412" depart="1236.00">
        <route edges="top1B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="413" depart="1239.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="414" depart="1242.00">
        <route edges="C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="415" depart="1245.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="416" depart="1248.00">
        <route edges="A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="417" depart="1251.00">
        <route edges="top1B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="418" depart="1254.00">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="419" depart="1257.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="420" depart="1260.00">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="421" depart="1263.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="422" depart="1266.00">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="423" depart="1269.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="424" depart="1272.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="425" depart="1275.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="426" depart="1278.00">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="427" depart="1281.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="428" depart="1284.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="429" depart="1287.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="430" depart="1290.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="431" depart="1293.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="432" depart="1296.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="433" depart="1299.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="434" depart="1302.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="435" depart="1305.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="436" depart="1308.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="437" depart="1311.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="438" depart="1314.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="439" depart="1317.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="440" depart="1320.00">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="441" depart="1323.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="442" depart="1326.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="443" depart="1329.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="444" depart="1332.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="445" depart="1335.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="446" depart="1338.00">
        <route edges="top2C2 C2C1"/>
    </vehicle>
    <vehicle id="447" depart="1341.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="448" depart="1344.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="449" depart="1347.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="450" depart="1350.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="451" depart="1353.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="452" depart="1356.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="453" depart="1359.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="454" depart="1362.00">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="455" depart="1365.00">
        <route edges="A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="456" depart="1368.00">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="457" depart="1371.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="458" depart="1374.00">
        <route edges="bottom1B0 B0B1"/>
    </vehicle>
    <vehicle id="459" depart="1377.00">
        <route edges="C1C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="460" depart="1380.00">
        <route edges="bottom1B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="461" depart="1383.00">
        <route edges="B1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="462" depart="1386.00">
        <route edges="C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="463" depart="1389.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="464" depart="1392.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="465" depart="1395.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="466" depart="1398.00">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="467" depart="1401.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="468" depart="1404.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="469" depart="1407.00">
        <route edges="top2C2 C2C1"/>
    </vehicle>
    <vehicle id="470" depart="1410.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="471" depart="1413.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="472" depart="1416.00">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="473" depart="1419.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="474" depart="1422.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="475" depart="1425.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="476" depart="1428.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="477" depart="1431.00">
        <route edges="right2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="478" depart="1434.00">
        <route edges="C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="479" depart="1437.00">
        <route edges="B0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="480" depart="1440.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="481" depart="1443.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="482" depart="1446.00">
        <route edges="C1C2 C2right2"/>
    </vehicle>
    <vehicle id="483" depart="1449.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="484" depart="1452.00">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="485" depart="1455.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="486" depart="1458.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="487" depart="1461.00">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="488" depart="1464.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="489" depart="1467.00">
        <route edges="right2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="490" depart="1470.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="491" depart="1473.00">
        <route edges="right2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="492" depart="1476.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="493" depart="1479.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="494" depart="1482.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="495" depart="1485.00">
        <route edges="left1A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="496" depart="1488.00">
        <route edges="right1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="497" depart="1491.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="498" depart="1494.00">
        <route edges="B1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="499" depart="1497.00">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="500" depart="1500.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="501" depart="1503.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="502" depart="1506.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="503" depart="1509.00">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="504" depart="1512.00">
        <route edges="right1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="505" depart="1515.00">
        <route edges="right0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="506" depart="1518.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="507" depart="1521.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="508" depart="1524.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="509" depart="1527.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="510" depart="1530.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="511" depart="1533.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="512" depart="1536.00">
        <route edges="B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="513" depart="1539.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="514" depart="1542.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="515" depart="1545.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="516" depart="1548.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="517" depart="1551.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="518" depart="1554.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="519" depart="1557.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="520" depart="1560.00">
        <route edges="B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="521" depart="1563.00">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="522" depart="1566.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="523" depart="1569.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="524" depart="1572.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="525" depart="1575.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="526" depart="1578.00">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="527" depart="1581.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="528" depart="1584.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="529" depart="1587.00">
        <route edges="bottom2C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="530" depart="1590.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="531" depart="1593.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="532" depart="1596.00">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="533" depart="1599.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="534" depart="1602.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="535" depart="1605.00">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="536" depart="1608.00">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="537" depart="1611.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="538" depart="1614.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="539" depart="1617.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="540" depart="1620.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="541" depart="1623.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="542" depart="1626.00">
        <route edges="right1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="543" depart="1629.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="544" depart="1632.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="545" depart="1635.00">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="546" depart="1638.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="547" depart="1641.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="548" depart="1644.00">
        <route edges="A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="549" depart="1647.00">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="550" depart="1650.00">
        <route edges="right1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="551" depart="1653.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="552" depart="1656.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="553" depart="1659.00">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="554" depart="1662.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="555" depart="1665.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="556" depart="1668.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="557" depart="1671.00">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="558" depart="1674.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="559" depart="1677.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="560" depart="1680.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="561" depart="1683.00">
        <route edges="top0A2 A2A1"/>
    </vehicle>
    <vehicle id="562" depart="1686.00">
        <route edges="right0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="563" depart="1689.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="564" depart="1692.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="565" depart="1695.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="566" depart="1698.00">
        <route edges="B2C2 C2C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="567" depart="1701.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="568" depart="1704.00">
        <route edges="right2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="569" depart="1707.00">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="570" depart="1710.00">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="571" depart="1713.00">
        <route edges="right0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="572" depart="1716.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="573" depart="1719.00">
        <route edges="right2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="574" depart="1722.00">
        <route edges="right2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="575" depart="1725.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="576" depart="1728.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="577" depart="1731.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="578" depart="1734.00">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="579" depart="1737.00">
        <route edges="B0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="580" depart="1740.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="581" depart="1743.00">
        <route edges="B0B1 B1C1"/>
    </vehicle>
    <vehicle id="582" depart="1746.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="583" depart="1749.00">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="584" depart="1752.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="585" depart="1755.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="586" depart="1758.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="587" depart="1761.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="588" depart="1764.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="589" depart="1767.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="590" depart="1770.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="591" depart="1773.00">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="592" depart="1776.00">
        <route edges="B2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="593" depart="1779.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="594" depart="1782.00">
        <route edges="left1A1 A1B1"/>
    </vehicle>
    <vehicle id="595" depart="1785.00">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="596" depart="1788.00">
        <route edges="C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="597" depart="1791.00">
        <route edges="bottom1B0 B0B1"/>
    </vehicle>
    <vehicle id="598" depart="1794.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="599" depart="1797.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="600" depart="1800.00">
        <route edges="B0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="601" depart="1803.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="602" depart="1806.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="603" depart="1809.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="604" depart="1812.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="605" depart="1815.00">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="606" depart="1818.00">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="607" depart="1821.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="608" depart="1824.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="609" depart="1827.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="610" depart="1830.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="611" depart="1833.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="612" depart="1836.00">
        <route edges="right1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="613" depart="1839.00">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="614" depart="1842.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="615" depart="1845.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="616" depart="1848.00">
        <route edges="top2C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="617" depart="1851.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="618" depart="1854.00">
        <route edges="B1B0 B0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="619" depart="1857.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="620" depart="1860.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="621" depart="1863.00">
        <route edges="A2A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="622" depart="1866.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="623" depart="1869.00">
        <route edges="left0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="624" depart="1872.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="625" depart="1875.00">
        <route edges="top0A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="626" depart="1878.00">
        <route edges="left0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="627" depart="1881.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="628" depart="1884.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="629" depart="1887.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="630" depart="1890.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="631" depart="1893.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="632" depart="1896.00">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="633" depart="1899.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="634" depart="1902.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="635" depart="1905.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="636" depart="1908.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="637" depart="1911.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="638" depart="1914.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="639" depart="1917.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="640" depart="1920.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="641" depart="1923.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="642" depart="1926.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="643" depart="1929.00">
        <route edges="B0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="644" depart="1932.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="645" depart="1935.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="646" depart="1938.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="647" depart="1941.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="648" depart="1944.00">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="649" depart="1947.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="650" depart="1950.00">
        <route edges="C1B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="651" depart="1953.00">
        <route edges="left1A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="652" depart="1956.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="653" depart="1959.00">
        <route edges="top0A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="654" depart="1962.00">
        <route edges="right2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="655" depart="1965.00">
        <route edges="B2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="656" depart="1968.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="657" depart="1971.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="658" depart="1974.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="659" depart="1977.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="660" depart="1980.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="661" depart="1983.00">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="662" depart="1986.00">
        <route edges="bottom1B0 B0C0"/>
    </vehicle>
    <vehicle id="663" depart="1989.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="664" depart="1992.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="665" depart="1995.00">
        <route edges="left2A2 A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="666" depart="1998.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="667" depart="2001.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="668" depart="2004.00">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="669" depart="2007.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="670" depart="2010.00">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="671" depart="2013.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="672" depart="2016.00">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="673" depart="2019.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="674" depart="2022.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="675" depart="2025.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="676" depart="2028.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="677" depart="2031.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="678" depart="2034.00">
        <route edges="B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="679" depart="2037.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="680" depart="2040.00">
        <route edges="A2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="681" depart="2043.00">
        <route edges="A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="682" depart="2046.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="683" depart="2049.00">
        <route edges="left2A2 A2B2"/>
    </vehicle>
    <vehicle id="684" depart="2052.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="685" depart="2055.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="686" depart="2058.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="687" depart="2061.00">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="688" depart="2064.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="689" depart="2067.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="690" depart="2070.00">
        <route edges="top2C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="691" depart="2073.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="692" depart="2076.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="693" depart="2079.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="694" depart="2082.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="695" depart="2085.00">
        <route edges="B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="696" depart="2088.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="697" depart="2091.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="698" depart="2094.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="699" depart="2097.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="700" depart="2100.00">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="701" depart="2103.00">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="702" depart="2106.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="703" depart="2109.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="704" depart="2112.00">
        <route edges="C1C0 C0B0"/>
    </vehicle>
    <vehicle id="705" depart="2115.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="706" depart="2118.00">
        <route edges="B0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="707" depart="2121.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="708" depart="2124.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="709" depart="2127.00">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="710" depart="2130.00">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="711" depart="2133.00">
        <route edges="left2A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="712" depart="2136.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="713" depart="2139.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="714" depart="2142.00">
        <route edges="right2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="715" depart="2145.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="716" depart="2148.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="717" depart="2151.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="718" depart="2154.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="719" depart="2157.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="720" depart="2160.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="721" depart="2163.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="722" depart="2166.00">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="723" depart="2169.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="724" depart="2172.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="725" depart="2175.00">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="726" depart="2178.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="727" depart="2181.00">
        <route edges="top1B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="728" depart="2184.00">
        <route edges="top0A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="729" depart="2187.00">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="730" depart="2190.00">
        <route edges="C1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="731" depart="2193.00">
        <route edges="A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="732" depart="2196.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="733" depart="2199.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="734" depart="2202.00">
        <route edges="B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="735" depart="2205.00">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="736" depart="2208.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="737" depart="2211.00">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="738" depart="2214.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="739" depart="2217.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="740" depart="2220.00">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="741" depart="2223.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="742" depart="2226.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="743" depart="2229.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="744" depart="2232.00">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="745" depart="2235.00">
        <route edges="C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="746" depart="2238.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="747" depart="2241.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="748" depart="2244.00">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="749" depart="2247.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="750" depart="2250.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="751" depart="2253.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="752" depart="2256.00">
        <route edges="left1A1 A1B1"/>
    </vehicle>
    <vehicle id="753" depart="2259.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="754" depart="2262.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="755" depart="2265.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="756" depart="2268.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="757" depart="2271.00">
        <route edges="A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="758" depart="2274.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="759" depart="2277.00">
        <route edges="right0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="760" depart="2280.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="761" depart="2283.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="762" depart="2286.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="763" depart="2289.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="764" depart="2292.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="765" depart="2295.00">
        <route edges="B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="766" depart="2298.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="767" depart="2301.00">
        <route edges="bottom0A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="768" depart="2304.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="769" depart="2307.00">
        <route edges="right2C2 C2C1"/>
    </vehicle>
    <vehicle id="770" depart="2310.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="771" depart="2313.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="772" depart="2316.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="773" depart="2319.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="774" depart="2322.00">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="775" depart="2325.00">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="776" depart="2328.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="777" depart="2331.00">
        <route edges="C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="778" depart="2334.00">
        <route edges="right2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="779" depart="2337.00">
        <route edges="left2A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="780" depart="2340.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="781" depart="2343.00">
        <route edges="top2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="782" depart="2346.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="783" depart="2349.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="784" depart="2352.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="785" depart="2355.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="786" depart="2358.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="787" depart="2361.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="788" depart="2364.00">
        <route edges="right2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="789" depart="2367.00">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="790" depart="2370.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="791" depart="2373.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="792" depart="2376.00">
        <route edges="left1A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="793" depart="2379.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="794" depart="2382.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="795" depart="2385.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="796" depart="2388.00">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="797" depart="2391.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="798" depart="2394.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="799" depart="2397.00">
        <route edges="C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="800" depart="2400.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="801" depart="2403.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="802" depart="2406.00">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="803" depart="2409.00">
        <route edges="C2C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="804" depart="2412.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="805" depart="2415.00">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="806" depart="2418.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="807" depart="2421.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="808" depart="2424.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="809" depart="2427.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="810" depart="2430.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="811" depart="2433.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="812" depart="2436.00">
        <route edges="right2C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="813" depart="2439.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="814" depart="2442.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="815" depart="2445.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="816" depart="2448.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="817" depart="2451.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="818" depart="2454.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="819" depart="2457.00">
        <route edges="A1A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="820" depart="2460.00">
        <route edges="C1C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="821" depart="2463.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="822" depart="2466.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="823" depart="2469.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="824" depart="2472.00">
        <route edges="C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="825" depart="2475.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="826" depart="2478.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="827" depart="2481.00">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="828" depart="2484.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="829" depart="2487.00">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="830" depart="2490.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="831" depart="2493.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="832" depart="2496.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="833" depart="2499.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="834" depart="2502.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="835" depart="2505.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="836" depart="2508.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="837" depart="2511.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="838" depart="2514.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="839" depart="2517.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="840" depart="2520.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="841" depart="2523.00">
        <route edges="left0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="842" depart="2526.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="843" depart="2529.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="844" depart="2532.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="845" depart="2535.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="846" depart="2538.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="847" depart="2541.00">
        <route edges="B0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="848" depart="2544.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="849" depart="2547.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="850" depart="2550.00">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="851" depart="2553.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="852" depart="2556.00">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="853" depart="2559.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="854" depart="2562.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="855" depart="2565.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="856" depart="2568.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="857" depart="2571.00">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="858" depart="2574.00">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="859" depart="2577.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="860" depart="2580.00">
        <route edges="left0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="861" depart="2583.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="862" depart="2586.00">
        <route edges="A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="863" depart="2589.00">
        <route edges="B2B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="864" depart="2592.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="865" depart="2595.00">
        <route edges="left2A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="866" depart="2598.00">
        <route edges="top2C2 C2B2"/>
    </vehicle>
    <vehicle id="867" depart="2601.00">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="868" depart="2604.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="869" depart="2607.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="870" depart="2610.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="871" depart="2613.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="872" depart="2616.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="873" depart="2619.00">
        <route edges="top0A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="874" depart="2622.00">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="875" depart="2625.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="876" depart="2628.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="877" depart="2631.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="878" depart="2634.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="879" depart="2637.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="880" depart="2640.00">
        <route edges="A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="881" depart="2643.00">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="882" depart="2646.00">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="883" depart="2649.00">
        <route edges="left0A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="884" depart="2652.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="885" depart="2655.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="886" depart="2658.00">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="887" depart="2661.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="888" depart="2664.00">
        <route edges="C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="889" depart="2667.00">
        <route edges="right2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="890" depart="2670.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="891" depart="2673.00">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="892" depart="2676.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="893" depart="2679.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="894" depart="2682.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="895" depart="2685.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="896" depart="2688.00">
        <route edges="B1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="897" depart="2691.00">
        <route edges="B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="898" depart="2694.00">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="899" depart="2697.00">
        <route edges="C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="900" depart="2700.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="901" depart="2703.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="902" depart="2706.00">
        <route edges="B1C1"/>
    </vehicle>
    <vehicle id="903" depart="2709.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="904" depart="2712.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="905" depart="2715.00">
        <route edges="B0B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="906" depart="2718.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="907" depart="2721.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="908" depart="2724.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="909" depart="2727.00">
        <route edges="A2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="910" depart="2730.00">
        <route edges="B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="911" depart="2733.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="912" depart="2736.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="913" depart="2739.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="914" depart="2742.00">
        <route edges="right2C2 C2top2"/>
    </vehicle>
    <vehicle id="915" depart="2745.00">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="916" depart="2748.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="917" depart="2751.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="918" depart="2754.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="919" depart="2757.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="920" depart="2760.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="921" depart="2763.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="922" depart="2766.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="923" depart="2769.00">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="924" depart="2772.00">
        <route edges="A1A2 A2left2"/>
    </vehicle>
    <vehicle id="925" depart="2775.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="926" depart="2778.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="927" depart="2781.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="928" depart="2784.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="929" depart="2787.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="930" depart="2790.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="931" depart="2793.00">
        <route edges="A1A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="932" depart="2796.00">
        <route edges="B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="933" depart="2799.00">
        <route edges="B0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="934" depart="2802.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="935" depart="2805.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="936" depart="2808.00">
        <route edges="B0B1 B1B2"/>
    </vehicle>
    <vehicle id="937" depart="2811.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="938" depart="2814.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="939" depart="2817.00">
        <route edges="right0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="940" depart="2820.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="941" depart="2823.00">
        <route edges="C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="942" depart="2826.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="943" depart="2829.00">
        <route edges="B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="944" depart="2832.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="945" depart="2835.00">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="946" depart="2838.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="947" depart="2841.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="948" depart="2844.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="949" depart="2847.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="950" depart="2850.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="951" depart="2853.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="952" depart="2856.00">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="953" depart="2859.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="954" depart="2862.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="955" depart="2865.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="956" depart="2868.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="957" depart="2871.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="958" depart="2874.00">
        <route edges="right2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="959" depart="2877.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="960" depart="2880.00">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="961" depart="2883.00">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="962" depart="2886.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="963" depart="2889.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="964" depart="2892.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="965" depart="2895.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="966" depart="2898.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="967" depart="2901.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="968" depart="2904.00">
        <route edges="bottom1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="969" depart="2907.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="970" depart="2910.00">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="971" depart="2913.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="972" depart="2916.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="973" depart="2919.00">
        <route edges="left1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="974" depart="2922.00">
        <route edges="B2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="975" depart="2925.00">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="976" depart="2928.00">
        <route edges="top1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="977" depart="2931.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="978" depart="2934.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="979" depart="2937.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="980" depart="2940.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="981" depart="2943.00">
        <route edges="C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="982" depart="2946.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="983" depart="2949.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="984" depart="2952.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="985" depart="2955.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="986" depart="2958.00">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="987" depart="2961.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="988" depart="2964.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="989" depart="2967.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="990" depart="2970.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="991" depart="2973.00">
        <route edges="B0B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="992" depart="2976.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="993" depart="2979.00">
        <route edges="right1C1 C1C0"/>
    </vehicle>
    <vehicle id="994" depart="2982.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="995" depart="2985.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="996" depart="2988.00">
        <route edges="A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="997" depart="2991.00">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="998" depart="2994.00">
        <route edges="right1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="999" depart="2997.00">
        <route edges="left1A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="1000" depart="3000.00">
        <route edges="A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1001" depart="3003.00">
        <route edges="A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1002" depart="3006.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1003" depart="3009.00">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1004" depart="3012.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1005" depart="3015.00">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1006" depart="3018.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1007" depart="3021.00">
        <route edges="top0A2 A2left2"/>
    </vehicle>
    <vehicle id="1008" depart="3024.00">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1009" depart="3027.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1010" depart="3030.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1011" depart="3033.00">
        <route edges="right1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1012" depart="3036.00">
        <route edges="right1C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="1013" depart="3039.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1014" depart="3042.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1015" depart="3045.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1016" depart="3048.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1017" depart="3051.00">
        <route edges="left2A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1018" depart="3054.00">
        <route edges="B1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1019" depart="3057.00">
        <route edges="A2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1020" depart="3060.00">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1021" depart="3063.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1022" depart="3066.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1023" depart="3069.00">
        <route edges="A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1024" depart="3072.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1025" depart="3075.00">
        <route edges="right1C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1026" depart="3078.00">
        <route edges="B1B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1027" depart="3081.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1028" depart="3084.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1029" depart="3087.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="1030" depart="3090.00">
        <route edges="C1C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1031" depart="3093.00">
        <route edges="right2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1032" depart="3096.00">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1033" depart="3099.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1034" depart="3102.00">
        <route edges="bottom2C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="1035" depart="3105.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1036" depart="3108.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1037" depart="3111.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1038" depart="3114.00">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1039" depart="3117.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1040" depart="3120.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1041" depart="3123.00">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1042" depart="3126.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1043" depart="3129.00">
        <route edges="B1B0 B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="1044" depart="3132.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1045" depart="3135.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1046" depart="3138.00">
        <route edges="B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1047" depart="3141.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1048" depart="3144.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1049" depart="3147.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1050" depart="3150.00">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1051" depart="3153.00">
        <route edges="A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1052" depart="3156.00">
        <route edges="B1C1 C1C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1053" depart="3159.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1054" depart="3162.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1055" depart="3165.00">
        <route edges="B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1056" depart="3168.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1057" depart="3171.00">
        <route edges="left2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1058" depart="3174.00">
        <route edges="bottom1B0 B0B1 B1B0"/>
    </vehicle>
    <vehicle id="1059" depart="3177.00">
        <route edges="B0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1060" depart="3180.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1061" depart="3183.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1062" depart="3186.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1063" depart="3189.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1064" depart="3192.00">
        <route edges="B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1065" depart="3195.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1066" depart="3198.00">
        <route edges="right0C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1067" depart="3201.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1068" depart="3204.00">
        <route edges="top0A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1069" depart="3207.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1070" depart="3210.00">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1071" depart="3213.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1072" depart="3216.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1073" depart="3219.00">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1074" depart="3222.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1075" depart="3225.00">
        <route edges="B2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1076" depart="3228.00">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1077" depart="3231.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1078" depart="3234.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1079" depart="3237.00">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1080" depart="3240.00">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1081" depart="3243.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1082" depart="3246.00">
        <route edges="left0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1083" depart="3249.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1084" depart="3252.00">
        <route edges="right1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1085" depart="3255.00">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1086" depart="3258.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1087" depart="3261.00">
        <route edges="left0A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1088" depart="3264.00">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1089" depart="3267.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1090" depart="3270.00">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1091" depart="3273.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1092" depart="3276.00">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1093" depart="3279.00">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1094" depart="3282.00">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1095" depart="3285.00">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1096" depart="3288.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1097" depart="3291.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1098" depart="3294.00">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1099" depart="3297.00">
        <route edges="left1A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1100" depart="3300.00">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1101" depart="3303.00">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1102" depart="3306.00">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1103" depart="3309.00">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1104" depart="3312.00">
        <route edges="A1A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1105" depart="3315.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1106" depart="3318.00">
        <route edges="B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1107" depart="3321.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1108" depart="3324.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1109" depart="3327.00">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1110" depart="3330.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1111" depart="3333.00">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1112" depart="3336.00">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1113" depart="3339.00">
        <route edges="right1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1114" depart="3342.00">
        <route edges="top2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1115" depart="3345.00">
        <route edges="bottom0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1116" depart="3348.00">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1117" depart="3351.00">
        <route edges="bottom0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1118" depart="3354.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1119" depart="3357.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1120" depart="3360.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1121" depart="3363.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1122" depart="3366.00">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1123" depart="3369.00">
        <route edges="right2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1124" depart="3372.00">
        <route edges="B0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1125" depart="3375.00">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1126" depart="3378.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1127" depart="3381.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1128" depart="3384.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1129" depart="3387.00">
        <route edges="right0C0 C0C1"/>
    </vehicle>
    <vehicle id="1130" depart="3390.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1131" depart="3393.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1132" depart="3396.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1133" depart="3399.00">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1134" depart="3402.00">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1135" depart="3405.00">
        <route edges="B2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1136" depart="3408.00">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1137" depart="3411.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1138" depart="3414.00">
        <route edges="C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1139" depart="3417.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1140" depart="3420.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1141" depart="3423.00">
        <route edges="top2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1142" depart="3426.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1143" depart="3429.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1144" depart="3432.00">
        <route edges="B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1145" depart="3435.00">
        <route edges="A0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1146" depart="3438.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1147" depart="3441.00">
        <route edges="left1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1148" depart="3444.00">
        <route edges="right1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1149" depart="3447.00">
        <route edges="top0A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1150" depart="3450.00">
        <route edges="B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1151" depart="3453.00">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1152" depart="3456.00">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1153" depart="3459.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1154" depart="3462.00">
        <route edges="right2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1155" depart="3465.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1156" depart="3468.00">
        <route edges="B2C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="1157" depart="3471.00">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1158" depart="3474.00">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1159" depart="3477.00">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1160" depart="3480.00">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1161" depart="3483.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1162" depart="3486.00">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1163" depart="3489.00">
        <route edges="top0A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1164" depart="3492.00">
        <route edges="top2C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="1165" depart="3495.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1166" depart="3498.00">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1167" depart="3501.00">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1168" depart="3504.00">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1169" depart="3507.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1170" depart="3510.00">
        <route edges="B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1171" depart="3513.00">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1172" depart="3516.00">
        <route edges="bottom2C0 C0right0"/>
    </vehicle>
    <vehicle id="1173" depart="3519.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1174" depart="3522.00">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1175" depart="3525.00">
        <route edges="right1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1176" depart="3528.00">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1177" depart="3531.00">
        <route edges="top1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1178" depart="3534.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1179" depart="3537.00">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1180" depart="3540.00">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1181" depart="3543.00">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1182" depart="3546.00">
        <route edges="bottom1B0 B0C0"/>
    </vehicle>
    <vehicle id="1183" depart="3549.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1184" depart="3552.00">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1185" depart="3555.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1186" depart="3558.00">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1187" depart="3561.00">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1188" depart="3564.00">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1189" depart="3567.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1190" depart="3570.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1191" depart="3573.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1192" depart="3576.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1193" depart="3579.00">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1194" depart="3582.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1195" depart="3585.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1196" depart="3588.00">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1197" depart="3591.00">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1198" depart="3594.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1199" depart="3597.00">
        <route edges="left0A0 A0A1"/>
    </vehicle>
</routes>
