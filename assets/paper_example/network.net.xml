<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,0.00,900.00,600.00" origBoundary="-300.00,0.00,900.00,600.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="10.36" length="12.07" shape="10.40,304.80 3.75,303.85 -0.84,301.10"/>
        <lane id=":1_0_1" index="1" speed="9.26" length="5.01" shape="10.40,301.60 5.44,300.89"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="10.36" length="12.44" shape="-0.84,301.10 -1.00,301.00 -3.85,296.25 -4.80,289.60"/>
        <lane id=":1_7_1" index="1" speed="9.26" length="14.34" shape="5.44,300.89 5.15,300.85 1.40,298.60 -0.85,294.85 -1.60,289.60"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="6.51" length="9.03" shape="4.80,289.60 5.15,292.05 6.20,293.80 7.95,294.85 10.40,295.20"/>
        <lane id=":1_2_1" index="1" speed="8.00" length="14.19" shape="1.60,289.60 2.15,293.45 3.80,296.20 6.55,297.85 10.40,298.40"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="6.51" length="9.03" shape="-10.40,295.20 -7.95,294.85 -6.20,293.80 -5.15,292.05 -4.80,289.60"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="20.00" length="20.80" shape="-10.40,295.20 10.40,295.20"/>
        <lane id=":1_5_1" index="1" speed="20.00" length="20.80" shape="-10.40,298.40 10.40,298.40"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.51" length="9.03" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="20.00" length="20.80" shape="295.20,310.40 295.20,289.60"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="9.26" length="19.35" shape="298.40,310.40 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="20.00" length="20.80" shape="310.40,304.80 289.60,304.80"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="9.26" length="19.35" shape="310.40,301.60 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="6.51" length="9.03" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="9.26" length="19.35" shape="301.60,289.60 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="6.51" length="9.03" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="20.00" length="20.80" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":2_8_1" index="1" speed="20.00" length="20.80" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="8.96" length="18.06" shape="604.80,293.60 604.10,298.50 602.00,302.00 598.50,304.10 593.60,304.80"/>
        <lane id=":3_0_1" index="1" speed="7.66" length="12.90" shape="601.60,293.60 601.10,297.10 599.60,299.60 597.10,301.10 593.60,301.60"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" speed="3.90" length="2.58" shape="593.60,295.20 594.30,295.10 594.80,294.80 595.10,294.30 595.20,293.60"/>
        <lane id=":3_2_1" index="1" speed="6.08" length="7.74" shape="593.60,298.40 595.70,298.10 597.20,297.20 598.10,295.70 598.40,293.60"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":4_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":4_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" speed="6.51" length="9.03" shape="295.20,10.40 294.85,7.95 293.80,6.20 292.05,5.15 289.60,4.80"/>
        <lane id=":5_0_1" index="1" speed="8.00" length="14.19" shape="298.40,10.40 297.85,6.55 296.20,3.80 293.45,2.15 289.60,1.60"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" speed="9.26" length="19.35" shape="298.40,10.40 299.15,5.15 301.40,1.40 305.15,-0.85 310.40,-1.60"/>
    </edge>
    <edge id=":5_3" function="internal">
        <lane id=":5_3_0" index="0" speed="6.51" length="9.03" shape="310.40,4.80 307.95,5.15 306.20,6.20 305.15,7.95 304.80,10.40"/>
    </edge>
    <edge id=":5_4" function="internal">
        <lane id=":5_4_0" index="0" speed="20.00" length="20.80" shape="310.40,4.80 289.60,4.80"/>
        <lane id=":5_4_1" index="1" speed="20.00" length="20.80" shape="310.40,1.60 289.60,1.60"/>
    </edge>
    <edge id=":5_6" function="internal">
        <lane id=":5_6_0" index="0" speed="20.00" length="20.80" shape="289.60,-4.80 310.40,-4.80"/>
        <lane id=":5_6_1" index="1" speed="20.00" length="20.80" shape="289.60,-1.60 310.40,-1.60"/>
    </edge>
    <edge id=":5_8" function="internal">
        <lane id=":5_8_0" index="0" speed="9.26" length="5.01" shape="289.60,-1.60 294.56,-0.89"/>
    </edge>
    <edge id=":5_9" function="internal">
        <lane id=":5_9_0" index="0" speed="9.26" length="14.34" shape="294.56,-0.89 294.85,-0.85 298.60,1.40 300.85,5.15 301.60,10.40"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="6.51" length="9.03" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="9.26" length="19.35" shape="598.40,10.40 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="20.00" length="20.80" shape="589.60,-4.80 610.40,-4.80"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="9.26" length="19.35" shape="589.60,-1.60 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>

    <edge id="1_2" from="1" to="2" priority="-1" length="300.00">
        <lane id="1_2_0" index="0" speed="20.00" length="300.00" shape="10.40,295.20 289.60,295.20"/>
        <lane id="1_2_1" index="1" speed="20.00" length="300.00" shape="10.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="1_4" from="1" to="4" priority="-1" length="300.00">
        <lane id="1_4_0" index="0" speed="20.00" length="300.00" shape="-4.80,289.60 -4.80,6.40"/>
        <lane id="1_4_1" index="1" speed="20.00" length="300.00" shape="-1.60,289.60 -1.60,6.40"/>
    </edge>
    <edge id="2_1" from="2" to="1" priority="-1" length="300.00">
        <lane id="2_1_0" index="0" speed="20.00" length="300.00" shape="289.60,304.80 10.40,304.80"/>
        <lane id="2_1_1" index="1" speed="20.00" length="300.00" shape="289.60,301.60 10.40,301.60"/>
    </edge>
    <edge id="2_3" from="2" to="3" priority="-1" length="300.00">
        <lane id="2_3_0" index="0" speed="20.00" length="300.00" shape="310.40,295.20 593.60,295.20"/>
        <lane id="2_3_1" index="1" speed="20.00" length="300.00" shape="310.40,298.40 593.60,298.40"/>
    </edge>
    <edge id="2_5" from="2" to="5" priority="-1" length="300.00">
        <lane id="2_5_0" index="0" speed="20.00" length="300.00" shape="295.20,289.60 295.20,10.40"/>
        <lane id="2_5_1" index="1" speed="20.00" length="300.00" shape="298.40,289.60 298.40,10.40"/>
    </edge>
    <edge id="3_2" from="3" to="2" priority="-1" length="300.00">
        <lane id="3_2_0" index="0" speed="20.00" length="300.00" shape="593.60,304.80 310.40,304.80"/>
        <lane id="3_2_1" index="1" speed="20.00" length="300.00" shape="593.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="3_6" from="3" to="6" priority="-1" length="300.00">
        <lane id="3_6_0" index="0" speed="20.00" length="300.00" shape="595.20,293.60 595.20,10.40"/>
        <lane id="3_6_1" index="1" speed="20.00" length="300.00" shape="598.40,293.60 598.40,10.40"/>
    </edge>
    <edge id="4_1" from="4" to="1" priority="-1" length="300.00">
        <lane id="4_1_0" index="0" speed="20.00" length="300.00" shape="4.80,6.40 4.80,289.60"/>
        <lane id="4_1_1" index="1" speed="20.00" length="300.00" shape="1.60,6.40 1.60,289.60"/>
    </edge>
    <edge id="4_5" from="4" to="5" priority="-1" length="300.00">
        <lane id="4_5_0" index="0" speed="20.00" length="300.00" shape="6.40,-4.80 289.60,-4.80"/>
        <lane id="4_5_1" index="1" speed="20.00" length="300.00" shape="6.40,-1.60 289.60,-1.60"/>
    </edge>
    <edge id="5_2" from="5" to="2" priority="-1" length="300.00">
        <lane id="5_2_0" index="0" speed="20.00" length="300.00" shape="304.80,10.40 304.80,289.60"/>
        <lane id="5_2_1" index="1" speed="20.00" length="300.00" shape="301.60,10.40 301.60,289.60"/>
    </edge>
    <edge id="5_4" from="5" to="4" priority="-1" length="300.00">
        <lane id="5_4_0" index="0" speed="20.00" length="300.00" shape="289.60,4.80 6.40,4.80"/>
        <lane id="5_4_1" index="1" speed="20.00" length="300.00" shape="289.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="5_6" from="5" to="6" priority="-1" length="300.00">
        <lane id="5_6_0" index="0" speed="20.00" length="300.00" shape="310.40,-4.80 589.60,-4.80"/>
        <lane id="5_6_1" index="1" speed="20.00" length="300.00" shape="310.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="6_3" from="6" to="3" priority="-1" length="300.00">
        <lane id="6_3_0" index="0" speed="20.00" length="300.00" shape="604.80,10.40 604.80,293.60"/>
        <lane id="6_3_1" index="1" speed="20.00" length="300.00" shape="601.60,10.40 601.60,293.60"/>
    </edge>
    <edge id="6_5" from="6" to="5" priority="-1" length="300.00">
        <lane id="6_5_0" index="0" speed="20.00" length="300.00" shape="589.60,4.80 310.40,4.80"/>
        <lane id="6_5_1" index="1" speed="20.00" length="300.00" shape="589.60,1.60 310.40,1.60"/>
    </edge>
    <edge id="6_D1" from="6" to="D1" priority="-1" length="300.00">
        <lane id="6_D1_0" index="0" speed="20.00" length="300.00" shape="610.40,-4.80 900.00,-4.80"/>
        <lane id="6_D1_1" index="1" speed="20.00" length="300.00" shape="610.40,-1.60 900.00,-1.60"/>
    </edge>
    <edge id="O1_1" from="O1" to="1" priority="-1" length="300.00">
        <lane id="O1_1_0" index="0" speed="20.00" length="300.00" shape="-300.00,295.20 -10.40,295.20"/>
        <lane id="O1_1_1" index="1" speed="20.00" length="300.00" shape="-300.00,298.40 -10.40,298.40"/>
    </edge>
    <edge id="O2_2" from="O2" to="2" priority="-1" length="300.00">
        <lane id="O2_2_0" index="0" speed="20.00" length="300.00" shape="295.20,600.00 295.20,310.40"/>
        <lane id="O2_2_1" index="1" speed="20.00" length="300.00" shape="298.40,600.00 298.40,310.40"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="30" state="ggrrGGG" name="main 2_1+O1_1"/>
        <phase duration="5"  state="yyrrGyy"/>
        <phase duration="30" state="rrGGGrr" name="side 4_1"/>
        <phase duration="5"  state="rryyGrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGrrrGGG" name="through 3_2+1_2"/>
        <phase duration="5"  state="rrryrrrGyy"/>
        <phase duration="30" state="GrrrGGrGrr" name="left 3_2+1_2"/>
        <phase duration="5"  state="GrrryGryrr"/>
        <phase duration="30" state="GGrrrGrrrr" name="through O2_2+5_2"/>
        <phase duration="5"  state="GyrrrGrrrr"/>
        <phase duration="30" state="GrGrrGGGrr" name="left O2_2+5_2"/>
        <phase duration="5"  state="yryrryyGrr"/>
    </tlLogic>
    <tlLogic id="3" type="static" programID="0" offset="0">
        <phase duration="30" state="rrGG" name="approach 2_3"/>
        <phase duration="5"  state="rryy"/>
        <phase duration="30" state="GGrr" name="approach 6_3"/>
        <phase duration="5"  state="yyrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="30" state="rrGG" name="approach 5_4"/>
        <phase duration="5"  state="rryy"/>
        <phase duration="30" state="GGrr" name="approach 1_4"/>
        <phase duration="5"  state="yyrr"/>
    </tlLogic>
    <tlLogic id="5" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGGGGg" name="main 6_5+4_5"/>
        <phase duration="5"  state="rrrGyyyyy"/>
        <phase duration="30" state="GGGGrrrrr" name="side 2_5"/>
        <phase duration="5"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrr" name="approach 3_6"/>
        <phase duration="5"  state="yyrr"/>
        <phase duration="30" state="rrGG" name="approach 5_6"/>
        <phase duration="5"  state="rryy"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="0.00" y="300.00" incLanes="2_1_0 2_1_1 4_1_0 4_1_1 O1_1_0 O1_1_1" intLanes=":1_7_0 :1_7_1 :1_2_0 :1_2_1 :1_4_0 :1_5_0 :1_5_1" shape="10.40,306.40 10.40,293.60 8.18,293.16 7.40,292.60 6.84,291.82 6.51,290.82 6.40,289.60 -6.40,289.60 -6.84,291.82 -7.40,292.60 -8.18,293.16 -9.18,293.49 -10.40,293.60 -10.40,300.00 -5.84,300.47 -2.59,301.66 2.59,304.74 5.84,305.93">
        <request index="0" response="1110000" foes="1110000" cont="1"/>
        <request index="1" response="1110000" foes="1110000" cont="1"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0001111" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="300.00" y="300.00" incLanes="O2_2_0 O2_2_1 3_2_0 3_2_1 5_2_0 5_2_1 1_2_0 1_2_1" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_8_0 :2_8_1" shape="293.60,310.40 300.00,310.40 301.16,308.18 302.60,307.40 304.62,306.84 307.22,306.51 310.40,306.40 310.40,293.60 308.18,293.16 307.40,292.60 306.84,291.82 306.51,290.82 306.40,289.60 293.60,289.60 293.16,291.82 292.60,292.60 291.82,293.16 290.82,293.49 289.60,293.60 289.60,306.40 291.82,306.84 292.60,307.40 293.16,308.18 293.49,309.18">
        <request index="0" response="0000000000" foes="0000001000" cont="0"/>
        <request index="1" response="0000000000" foes="1111001000" cont="0"/>
        <request index="2" response="0000000000" foes="1100011000" cont="0"/>
        <request index="3" response="0000000111" foes="0000000111" cont="0"/>
        <request index="4" response="1101000100" foes="1101000100" cont="0"/>
        <request index="5" response="0000000000" foes="1100000000" cont="0"/>
        <request index="6" response="0000000010" foes="1100010010" cont="0"/>
        <request index="7" response="0000000010" foes="0000000010" cont="0"/>
        <request index="8" response="0001100110" foes="0001110110" cont="0"/>
        <request index="9" response="0001100110" foes="0001110110" cont="0"/>
    </junction>
    <junction id="3" type="traffic_light" x="600.00" y="300.00" incLanes="6_3_0 6_3_1 2_3_0 2_3_1" intLanes=":3_0_0 :3_0_1 :3_2_0 :3_2_1" shape="606.40,293.60 593.60,293.60 593.60,306.40 597.51,306.04 600.71,304.98 603.20,303.20 604.98,300.71 606.04,297.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="0.00" y="0.00" incLanes="1_4_0 1_4_1 5_4_0 5_4_1" intLanes=":4_0_0 :4_0_1 :4_2_0 :4_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="5" type="traffic_light" x="300.00" y="0.00" incLanes="2_5_0 2_5_1 6_5_0 6_5_1 4_5_0 4_5_1" intLanes=":5_0_0 :5_0_1 :5_2_0 :5_3_0 :5_4_0 :5_4_1 :5_6_0 :5_6_1 :5_9_0" shape="293.60,10.40 306.40,10.40 306.84,8.18 307.40,7.40 308.18,6.84 309.18,6.51 310.40,6.40 310.40,-6.40 289.60,-6.40 289.60,6.40 291.82,6.84 292.60,7.40 293.16,8.18 293.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="6" type="traffic_light" x="600.00" y="0.00" incLanes="3_6_0 3_6_1 5_6_0 5_6_1" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0" shape="593.60,10.40 606.40,10.40 606.51,7.22 606.84,4.62 607.40,2.60 608.18,1.16 609.18,0.29 610.40,0.00 610.40,-6.40 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="D1" type="dead_end" x="900.00" y="0.00" incLanes="6_D1_0 6_D1_1" intLanes="" shape="900.00,-6.40 900.00,0.00"/>
    <junction id="O1" type="dead_end" x="-300.00" y="300.00" incLanes="" intLanes="" shape="-300.00,300.00 -300.00,293.60"/>
    <junction id="O2" type="dead_end" x="300.00" y="600.00" incLanes="" intLanes="" shape="300.00,600.00 293.60,600.00"/>

    <junction id=":1_7_0" type="internal" x="-0.84" y="301.10" incLanes=":1_0_0 O1_1_0 O1_1_1" intLanes=":1_4_0 :1_5_0 :1_5_1"/>
    <junction id=":1_7_1" type="internal" x="5.44" y="300.89" incLanes=":1_0_1 O1_1_0 O1_1_1" intLanes=":1_4_0 :1_5_0 :1_5_1"/>
    <junction id=":5_9_0" type="internal" x="294.56" y="-0.89" incLanes=":5_8_0 6_5_0 6_5_1" intLanes=":5_2_0 :5_4_0 :5_4_1"/>

    <connection from="1_2" to="2_5" fromLane="0" toLane="0" via=":2_7_0" tl="2" linkIndex="7" dir="r" state="o"/>
    <connection from="1_2" to="2_3" fromLane="0" toLane="0" via=":2_8_0" tl="2" linkIndex="8" dir="s" state="o"/>
    <connection from="1_2" to="2_3" fromLane="1" toLane="1" via=":2_8_1" tl="2" linkIndex="9" dir="s" state="o"/>
    <connection from="1_4" to="4_5" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="l" state="O"/>
    <connection from="1_4" to="4_5" fromLane="1" toLane="1" via=":4_0_1" tl="4" linkIndex="1" dir="l" state="O"/>
    <connection from="2_1" to="1_4" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="l" state="o"/>
    <connection from="2_1" to="1_4" fromLane="1" toLane="1" via=":1_0_1" tl="1" linkIndex="1" dir="l" state="o"/>
    <connection from="2_3" to="3_6" fromLane="0" toLane="0" via=":3_2_0" tl="3" linkIndex="2" dir="r" state="O"/>
    <connection from="2_3" to="3_6" fromLane="1" toLane="1" via=":3_2_1" tl="3" linkIndex="3" dir="r" state="O"/>
    <connection from="2_5" to="5_4" fromLane="0" toLane="0" via=":5_0_0" tl="5" linkIndex="0" dir="r" state="o"/>
    <connection from="2_5" to="5_4" fromLane="1" toLane="1" via=":5_0_1" tl="5" linkIndex="1" dir="r" state="o"/>
    <connection from="2_5" to="5_6" fromLane="1" toLane="1" via=":5_2_0" tl="5" linkIndex="2" dir="l" state="o"/>
    <connection from="3_2" to="2_1" fromLane="0" toLane="0" via=":2_3_0" tl="2" linkIndex="3" dir="s" state="o"/>
    <connection from="3_2" to="2_5" fromLane="1" toLane="1" via=":2_4_0" tl="2" linkIndex="4" dir="l" state="o"/>
    <connection from="3_6" to="6_5" fromLane="0" toLane="0" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="O"/>
    <connection from="3_6" to="6_D1" fromLane="1" toLane="1" via=":6_1_0" tl="6" linkIndex="1" dir="l" state="o"/>
    <connection from="4_1" to="1_2" fromLane="0" toLane="0" via=":1_2_0" tl="1" linkIndex="2" dir="r" state="o"/>
    <connection from="4_1" to="1_2" fromLane="1" toLane="1" via=":1_2_1" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="4_5" to="5_6" fromLane="0" toLane="0" via=":5_6_0" tl="5" linkIndex="6" dir="s" state="O"/>
    <connection from="4_5" to="5_6" fromLane="1" toLane="1" via=":5_6_1" tl="5" linkIndex="7" dir="s" state="O"/>
    <connection from="4_5" to="5_2" fromLane="1" toLane="1" via=":5_8_0" tl="5" linkIndex="8" dir="l" state="o"/>
    <connection from="5_2" to="2_3" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="r" state="O"/>
    <connection from="5_2" to="2_1" fromLane="1" toLane="1" via=":2_6_0" tl="2" linkIndex="6" dir="l" state="o"/>
    <connection from="5_4" to="4_1" fromLane="0" toLane="0" via=":4_2_0" tl="4" linkIndex="2" dir="r" state="O"/>
    <connection from="5_4" to="4_1" fromLane="1" toLane="1" via=":4_2_1" tl="4" linkIndex="3" dir="r" state="O"/>
    <connection from="5_6" to="6_D1" fromLane="0" toLane="0" via=":6_2_0" tl="6" linkIndex="2" dir="s" state="O"/>
    <connection from="5_6" to="6_3" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="l" state="O"/>
    <connection from="6_3" to="3_2" fromLane="0" toLane="0" via=":3_0_0" tl="3" linkIndex="0" dir="l" state="O"/>
    <connection from="6_3" to="3_2" fromLane="1" toLane="1" via=":3_0_1" tl="3" linkIndex="1" dir="l" state="O"/>
    <connection from="6_5" to="5_2" fromLane="0" toLane="0" via=":5_3_0" tl="5" linkIndex="3" dir="r" state="O"/>
    <connection from="6_5" to="5_4" fromLane="0" toLane="0" via=":5_4_0" tl="5" linkIndex="4" dir="s" state="O"/>
    <connection from="6_5" to="5_4" fromLane="1" toLane="1" via=":5_4_1" tl="5" linkIndex="5" dir="s" state="O"/>
    <connection from="O1_1" to="1_4" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="O"/>
    <connection from="O1_1" to="1_2" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="O"/>
    <connection from="O1_1" to="1_2" fromLane="1" toLane="1" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="O"/>
    <connection from="O2_2" to="2_1" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="O"/>
    <connection from="O2_2" to="2_5" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="O"/>
    <connection from="O2_2" to="2_3" fromLane="1" toLane="1" via=":2_2_0" tl="2" linkIndex="2" dir="l" state="O"/>

    <connection from=":1_0" to="1_4" fromLane="0" toLane="0" via=":1_7_0" dir="l" state="m"/>
    <connection from=":1_7" to="1_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_0" to="1_4" fromLane="1" toLane="1" via=":1_7_1" dir="l" state="m"/>
    <connection from=":1_7" to="1_4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":1_2" to="1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_2" to="1_2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1_4" to="1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_5" to="1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_3" to="2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_4" to="2_5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_5" to="2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_6" to="2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_7" to="2_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_8" to="2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_0" to="3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_0" to="3_2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":3_2" to="3_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_2" to="3_6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":4_0" to="4_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="4_5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":4_2" to="4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_2" to="4_1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":5_0" to="5_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_0" to="5_4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":5_2" to="5_6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":5_3" to="5_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_4" to="5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_4" to="5_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_6" to="5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_6" to="5_6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_8" to="5_2" fromLane="0" toLane="1" via=":5_9_0" dir="l" state="m"/>
    <connection from=":5_9" to="5_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_0" to="6_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="6_D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_2" to="6_D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_3" to="6_3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
