<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-900.00,100.00,1640.00,1880.00" origBoundary="-900.00,100.00,1640.00,1880.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="20.00" length="20.80" shape="110.40,1024.80 89.60,1024.80"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="9.26" length="5.01" shape="110.40,1021.60 105.44,1020.89"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="9.26" length="14.34" shape="105.44,1020.89 105.15,1020.85 101.40,1018.60 99.15,1014.85 98.40,1009.60"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="6.51" length="9.03" shape="104.80,1009.60 105.15,1012.05 106.20,1013.80 107.95,1014.85 110.40,1015.20"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="9.26" length="19.35" shape="101.60,1009.60 100.85,1014.85 98.60,1018.60 94.85,1020.85 89.60,1021.60"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="6.51" length="9.03" shape="89.60,1015.20 92.05,1014.85 93.80,1013.80 94.85,1012.05 95.20,1009.60"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="20.00" length="20.80" shape="89.60,1015.20 110.40,1015.20"/>
        <lane id=":1_5_1" index="1" speed="20.00" length="20.80" shape="89.60,1018.40 110.40,1018.40"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="6.51" length="9.03" shape="435.20,650.40 434.85,647.95 433.80,646.20 432.05,645.15 429.60,644.80"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" speed="20.00" length="25.70" shape="435.20,650.40 435.20,624.70"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" speed="16.27" length="36.37" shape="438.40,650.40 439.90,644.55 444.41,638.32 451.91,631.69 462.42,624.68"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" speed="12.12" length="33.94" shape="438.40,650.40 440.19,645.15 445.58,641.40 454.55,639.15 467.11,638.40"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" speed="10.29" length="24.17" shape="467.11,644.80 457.35,645.15 450.38,646.20 446.19,647.95 444.80,650.40"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" speed="20.00" length="37.51" shape="467.11,644.80 429.60,644.80"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" speed="12.69" length="37.27" shape="467.11,641.60 454.55,640.54 445.58,637.37 440.19,632.09 438.40,624.70"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" speed="7.77" length="23.83" shape="467.11,641.60 461.08,639.66 457.97,635.02 458.25,629.44 462.42,624.68"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" speed="5.51" length="11.05" shape="465.71,630.17 462.66,632.37 461.87,633.94 463.35,634.89 467.11,635.20"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" speed="14.77" length="29.89" shape="465.71,630.17 456.56,636.14 450.03,641.50 446.11,646.25 444.80,650.40"/>
    </edge>
    <edge id=":10_10" function="internal">
        <lane id=":10_10_0" index="0" speed="20.00" length="39.26" shape="465.71,630.17 457.86,634.63 448.19,639.41 438.26,643.24 429.60,644.80"/>
    </edge>
    <edge id=":10_11" function="internal">
        <lane id=":10_11_0" index="0" speed="10.12" length="32.95" shape="464.07,627.43 454.87,632.13 446.62,634.21 440.68,632.21 438.40,624.70"/>
    </edge>
    <edge id=":10_12" function="internal">
        <lane id=":10_12_0" index="0" speed="7.77" length="18.82" shape="444.80,624.70 445.80,627.08 448.79,627.42 453.79,625.70 460.77,621.94"/>
    </edge>
    <edge id=":10_13" function="internal">
        <lane id=":10_13_0" index="0" speed="10.88" length="27.14" shape="444.80,624.70 446.19,629.29 450.38,632.57 457.35,634.54 467.11,635.20"/>
    </edge>
    <edge id=":10_14" function="internal">
        <lane id=":10_14_0" index="0" speed="20.00" length="25.70" shape="444.80,624.70 444.80,650.40"/>
    </edge>
    <edge id=":10_15" function="internal">
        <lane id=":10_15_0" index="0" speed="10.14" length="23.44" shape="441.60,624.70 440.85,632.09 438.60,637.37 434.85,640.54 429.60,641.60"/>
    </edge>
    <edge id=":10_16" function="internal">
        <lane id=":10_16_0" index="0" speed="7.74" length="13.23" shape="429.60,635.20 432.05,634.54 433.80,632.57 434.85,629.29 435.20,624.70"/>
    </edge>
    <edge id=":10_17" function="internal">
        <lane id=":10_17_0" index="0" speed="20.00" length="34.21" shape="429.60,635.20 437.48,633.85 445.72,630.50 453.69,626.18 460.77,621.94"/>
    </edge>
    <edge id=":10_18" function="internal">
        <lane id=":10_18_0" index="0" speed="20.00" length="37.51" shape="429.60,635.20 467.11,635.20"/>
    </edge>
    <edge id=":10_19" function="internal">
        <lane id=":10_19_0" index="0" speed="9.26" length="19.35" shape="429.60,638.40 434.85,639.15 438.60,641.40 440.85,645.15 441.60,650.40"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="6.51" length="9.03" shape="255.20,650.40 254.85,647.95 253.80,646.20 252.05,645.15 249.60,644.80"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" speed="20.00" length="20.80" shape="255.20,650.40 255.20,629.60"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" speed="9.26" length="19.35" shape="258.40,650.40 259.15,645.15 261.40,641.40 265.15,639.15 270.40,638.40"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" speed="6.51" length="9.03" shape="270.40,644.80 267.95,645.15 266.20,646.20 265.15,647.95 264.80,650.40"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" speed="20.00" length="20.80" shape="270.40,644.80 249.60,644.80"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" speed="9.26" length="19.35" shape="270.40,641.60 265.15,640.85 261.40,638.60 259.15,634.85 258.40,629.60"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" speed="6.51" length="9.03" shape="264.80,629.60 265.15,632.05 266.20,633.80 267.95,634.85 270.40,635.20"/>
    </edge>
    <edge id=":11_7" function="internal">
        <lane id=":11_7_0" index="0" speed="20.00" length="20.80" shape="264.80,629.60 264.80,650.40"/>
    </edge>
    <edge id=":11_8" function="internal">
        <lane id=":11_8_0" index="0" speed="9.26" length="19.35" shape="261.60,629.60 260.85,634.85 258.60,638.60 254.85,640.85 249.60,641.60"/>
    </edge>
    <edge id=":11_9" function="internal">
        <lane id=":11_9_0" index="0" speed="6.51" length="9.03" shape="249.60,635.20 252.05,634.85 253.80,633.80 254.85,632.05 255.20,629.60"/>
    </edge>
    <edge id=":11_10" function="internal">
        <lane id=":11_10_0" index="0" speed="20.00" length="20.80" shape="249.60,635.20 270.40,635.20"/>
    </edge>
    <edge id=":11_11" function="internal">
        <lane id=":11_11_0" index="0" speed="9.26" length="19.35" shape="249.60,638.40 254.85,639.15 258.60,641.40 260.85,645.15 261.60,650.40"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="20.00" length="20.80" shape="95.20,650.40 95.20,629.60"/>
        <lane id=":12_0_1" index="1" speed="20.00" length="20.80" shape="98.40,650.40 98.40,629.60"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" speed="9.26" length="5.01" shape="98.40,650.40 99.11,645.44"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" speed="9.26" length="14.34" shape="99.11,645.44 99.15,645.15 101.40,641.40 105.15,639.15 110.40,638.40"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" speed="6.51" length="9.03" shape="110.40,644.80 107.95,645.15 106.20,646.20 105.15,647.95 104.80,650.40"/>
        <lane id=":12_3_1" index="1" speed="8.00" length="14.19" shape="110.40,641.60 106.55,642.15 103.80,643.80 102.15,646.55 101.60,650.40"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" speed="9.26" length="19.35" shape="110.40,641.60 105.15,640.85 101.40,638.60 99.15,634.85 98.40,629.60"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" speed="6.51" length="9.03" shape="104.80,629.60 105.15,632.05 106.20,633.80 107.95,634.85 110.40,635.20"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" speed="20.00" length="20.80" shape="104.80,629.60 104.80,650.40"/>
        <lane id=":12_7_1" index="1" speed="20.00" length="20.80" shape="101.60,629.60 101.60,650.40"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" speed="6.51" length="9.03" shape="95.20,110.40 94.85,107.95 93.80,106.20 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" speed="9.26" length="19.35" shape="98.40,110.40 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" speed="6.51" length="9.03" shape="110.40,104.80 107.95,105.15 106.20,106.20 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" speed="20.00" length="20.80" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":13_3_1" index="1" speed="20.00" length="20.80" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" speed="20.00" length="20.80" shape="89.60,95.20 110.40,95.20"/>
    </edge>
    <edge id=":13_6" function="internal">
        <lane id=":13_6_0" index="0" speed="9.26" length="5.01" shape="89.60,98.40 94.56,99.11"/>
    </edge>
    <edge id=":13_7" function="internal">
        <lane id=":13_7_0" index="0" speed="9.26" length="14.34" shape="94.56,99.11 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" speed="20.00" length="20.80" shape="255.20,390.40 255.20,369.60"/>
        <lane id=":14_0_1" index="1" speed="20.00" length="20.80" shape="258.40,390.40 258.40,369.60"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" speed="9.26" length="5.01" shape="258.40,390.40 259.11,385.44"/>
    </edge>
    <edge id=":14_9" function="internal">
        <lane id=":14_9_0" index="0" speed="9.26" length="14.34" shape="259.11,385.44 259.15,385.15 261.40,381.40 265.15,379.15 270.40,378.40"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" speed="6.51" length="9.03" shape="270.40,384.80 267.95,385.15 266.20,386.20 265.15,387.95 264.80,390.40"/>
        <lane id=":14_3_1" index="1" speed="8.00" length="14.19" shape="270.40,381.60 266.55,382.15 263.80,383.80 262.15,386.55 261.60,390.40"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" speed="9.26" length="19.35" shape="270.40,381.60 265.15,380.85 261.40,378.60 259.15,374.85 258.40,369.60"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" speed="6.51" length="9.03" shape="264.80,369.60 265.15,372.05 266.20,373.80 267.95,374.85 270.40,375.20"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" speed="20.00" length="20.80" shape="264.80,369.60 264.80,390.40"/>
        <lane id=":14_7_1" index="1" speed="20.00" length="20.80" shape="261.60,369.60 261.60,390.40"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" speed="6.51" length="9.03" shape="435.20,390.40 434.85,387.95 433.80,386.20 432.05,385.15 429.60,384.80"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" speed="20.00" length="20.80" shape="435.20,390.40 435.20,369.60"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" speed="9.26" length="19.35" shape="438.40,390.40 439.15,385.15 441.40,381.40 445.15,379.15 450.40,378.40"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" speed="6.51" length="9.03" shape="450.40,384.80 447.95,385.15 446.20,386.20 445.15,387.95 444.80,390.40"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" speed="20.00" length="20.80" shape="450.40,384.80 429.60,384.80"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" speed="9.26" length="19.35" shape="450.40,381.60 445.15,380.85 441.40,378.60 439.15,374.85 438.40,369.60"/>
    </edge>
    <edge id=":15_6" function="internal">
        <lane id=":15_6_0" index="0" speed="6.51" length="9.03" shape="444.80,369.60 445.15,372.05 446.20,373.80 447.95,374.85 450.40,375.20"/>
    </edge>
    <edge id=":15_7" function="internal">
        <lane id=":15_7_0" index="0" speed="20.00" length="20.80" shape="444.80,369.60 444.80,390.40"/>
    </edge>
    <edge id=":15_8" function="internal">
        <lane id=":15_8_0" index="0" speed="9.26" length="19.35" shape="441.60,369.60 440.85,374.85 438.60,378.60 434.85,380.85 429.60,381.60"/>
    </edge>
    <edge id=":15_9" function="internal">
        <lane id=":15_9_0" index="0" speed="6.51" length="9.03" shape="429.60,375.20 432.05,374.85 433.80,373.80 434.85,372.05 435.20,369.60"/>
    </edge>
    <edge id=":15_10" function="internal">
        <lane id=":15_10_0" index="0" speed="20.00" length="20.80" shape="429.60,375.20 450.40,375.20"/>
    </edge>
    <edge id=":15_11" function="internal">
        <lane id=":15_11_0" index="0" speed="9.26" length="19.35" shape="429.60,378.40 434.85,379.15 438.60,381.40 440.85,385.15 441.60,390.40"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="6.51" length="9.03" shape="635.20,650.40 634.85,647.95 633.80,646.20 632.05,645.15 629.60,644.80"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" speed="20.00" length="20.80" shape="635.20,650.40 635.20,629.60"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" speed="9.26" length="19.35" shape="638.40,650.40 639.15,645.15 641.40,641.40 645.15,639.15 650.40,638.40"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" speed="6.51" length="9.03" shape="650.40,644.80 647.95,645.15 646.20,646.20 645.15,647.95 644.80,650.40"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" speed="20.00" length="20.80" shape="650.40,644.80 629.60,644.80"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" speed="9.26" length="19.35" shape="650.40,641.60 645.15,640.85 641.40,638.60 639.15,634.85 638.40,629.60"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" speed="6.51" length="9.03" shape="644.80,629.60 645.15,632.05 646.20,633.80 647.95,634.85 650.40,635.20"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" speed="20.00" length="20.80" shape="644.80,629.60 644.80,650.40"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" speed="9.26" length="19.35" shape="641.60,629.60 640.85,634.85 638.60,638.60 634.85,640.85 629.60,641.60"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" speed="6.51" length="9.03" shape="629.60,635.20 632.05,634.85 633.80,633.80 634.85,632.05 635.20,629.60"/>
    </edge>
    <edge id=":16_10" function="internal">
        <lane id=":16_10_0" index="0" speed="20.00" length="20.80" shape="629.60,635.20 650.40,635.20"/>
    </edge>
    <edge id=":16_11" function="internal">
        <lane id=":16_11_0" index="0" speed="9.26" length="19.35" shape="629.60,638.40 634.85,639.15 638.60,641.40 640.85,645.15 641.60,650.40"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" speed="5.65" length="9.26" shape="635.20,535.30 634.83,532.54 633.74,531.06 631.91,530.88 629.35,531.99"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" speed="20.00" length="22.93" shape="635.20,535.30 635.20,512.38"/>
        <lane id=":17_1_1" index="1" speed="20.00" length="22.93" shape="638.40,535.30 638.40,512.38"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" speed="20.00" length="22.93" shape="644.80,512.38 644.80,535.30"/>
        <lane id=":17_3_1" index="1" speed="20.00" length="22.93" shape="641.60,512.38 641.60,535.30"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" speed="12.93" length="3.59" shape="641.60,512.38 640.88,515.89"/>
    </edge>
    <edge id=":17_9" function="internal">
        <lane id=":17_9_0" index="0" speed="12.93" length="19.15" shape="640.88,515.89 640.73,516.63 638.13,520.86 633.78,525.06 627.70,529.25"/>
    </edge>
    <edge id=":17_6" function="internal">
        <lane id=":17_6_0" index="0" speed="10.97" length="16.20" shape="624.41,523.76 629.13,520.62 632.50,517.67 634.53,514.93 635.20,512.38"/>
        <lane id=":17_6_1" index="1" speed="11.99" length="19.46" shape="626.05,526.50 631.46,522.84 635.31,519.27 637.63,515.78 638.40,512.38"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" speed="8.80" length="24.59" shape="626.05,526.50 632.86,523.55 637.71,524.04 640.63,527.95 641.60,535.30"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" speed="7.22" length="11.37" shape="835.20,650.40 834.68,647.95 833.10,646.20 830.48,645.15 826.80,644.80"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" speed="20.00" length="22.28" shape="835.20,650.40 835.02,644.20 834.36,639.61 833.05,635.14 830.92,629.29"/>
        <lane id=":18_1_1" index="1" speed="20.00" length="22.28" shape="838.40,650.40 838.19,644.03 837.46,639.06 836.08,634.20 833.92,628.18"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" speed="20.00" length="24.53" shape="839.92,625.96 842.15,632.33 843.66,637.95 844.53,643.68 844.80,650.40"/>
        <lane id=":18_3_1" index="1" speed="20.00" length="24.53" shape="836.92,627.07 839.11,633.27 840.56,638.50 841.36,643.85 841.60,650.40"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" speed="8.86" length="5.43" shape="836.92,627.07 838.07,632.38"/>
    </edge>
    <edge id=":18_9" function="internal">
        <lane id=":18_9_0" index="0" speed="8.86" length="16.98" shape="838.07,632.38 838.30,633.43 837.08,637.97 833.25,640.69 826.80,641.60"/>
    </edge>
    <edge id=":18_6" function="internal">
        <lane id=":18_6_0" index="0" speed="5.88" length="9.11" shape="826.80,635.20 829.42,634.83 830.98,633.72 831.48,631.88 830.92,629.29"/>
        <lane id=":18_6_1" index="1" speed="7.52" length="15.76" shape="826.80,638.40 831.34,637.76 834.03,635.85 834.89,632.65 833.92,628.18"/>
    </edge>
    <edge id=":18_8" function="internal">
        <lane id=":18_8_0" index="0" speed="9.77" length="21.65" shape="826.80,638.40 833.28,639.15 837.90,641.40 840.68,645.15 841.60,650.40"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="6.51" length="9.03" shape="635.20,390.40 634.85,387.95 633.80,386.20 632.05,385.15 629.60,384.80"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" speed="20.00" length="20.80" shape="635.20,390.40 635.20,369.60"/>
        <lane id=":19_1_1" index="1" speed="20.00" length="20.80" shape="638.40,390.40 638.40,369.60"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="20.00" length="20.80" shape="644.80,369.60 644.80,390.40"/>
        <lane id=":19_3_1" index="1" speed="20.00" length="20.80" shape="641.60,369.60 641.60,390.40"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="9.26" length="5.01" shape="641.60,369.60 640.89,374.56"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" speed="9.26" length="14.34" shape="640.89,374.56 640.85,374.85 638.60,378.60 634.85,380.85 629.60,381.60"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" speed="6.51" length="9.03" shape="629.60,375.20 632.05,374.85 633.80,373.80 634.85,372.05 635.20,369.60"/>
        <lane id=":19_6_1" index="1" speed="8.00" length="14.19" shape="629.60,378.40 633.45,377.85 636.20,376.20 637.85,373.45 638.40,369.60"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" speed="9.26" length="19.35" shape="629.60,378.40 634.85,379.15 638.60,381.40 640.85,385.15 641.60,390.40"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="20.00" length="20.80" shape="650.40,1024.80 629.60,1024.80"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="9.26" length="5.01" shape="650.40,1021.60 645.44,1020.89"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="9.26" length="14.34" shape="645.44,1020.89 645.15,1020.85 641.40,1018.60 639.15,1014.85 638.40,1009.60"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="6.51" length="9.03" shape="644.80,1009.60 645.15,1012.05 646.20,1013.80 647.95,1014.85 650.40,1015.20"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="9.26" length="19.35" shape="641.60,1009.60 640.85,1014.85 638.60,1018.60 634.85,1020.85 629.60,1021.60"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="6.51" length="9.03" shape="629.60,1015.20 632.05,1014.85 633.80,1013.80 634.85,1012.05 635.20,1009.60"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="20.00" length="20.80" shape="629.60,1015.20 650.40,1015.20"/>
        <lane id=":2_5_1" index="1" speed="20.00" length="20.80" shape="629.60,1018.40 650.40,1018.40"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" speed="9.27" length="29.40" shape="635.20,139.71 634.60,127.18 632.81,119.33 629.82,116.15 625.63,117.64"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" speed="13.63" length="43.16" shape="635.20,139.71 634.11,124.44 630.84,113.53 625.39,106.98 617.76,104.80"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" speed="7.49" length="23.71" shape="638.40,139.71 640.57,133.95 645.60,131.27 651.26,132.04 655.29,136.68"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" speed="5.86" length="13.73" shape="649.29,138.90 647.33,134.41 645.92,133.04 645.08,134.81 644.80,139.71"/>
    </edge>
    <edge id=":20_4" function="internal">
        <lane id=":20_4_0" index="0" speed="11.38" length="37.05" shape="649.29,138.90 643.51,125.95 637.63,118.09 631.67,115.32 625.63,117.64"/>
    </edge>
    <edge id=":20_5" function="internal">
        <lane id=":20_5_0" index="0" speed="17.61" length="53.03" shape="652.29,137.79 645.11,121.96 636.95,110.65 627.84,103.86 617.76,101.60"/>
    </edge>
    <edge id=":20_6" function="internal">
        <lane id=":20_6_0" index="0" speed="18.84" length="60.80" shape="617.76,95.20 629.88,97.72 640.68,105.29 650.15,117.91 658.29,135.57"/>
    </edge>
    <edge id=":20_7" function="internal">
        <lane id=":20_7_0" index="0" speed="15.80" length="58.38" shape="617.76,95.20 629.59,97.98 638.04,106.33 643.11,120.24 644.80,139.71"/>
    </edge>
    <edge id=":20_8" function="internal">
        <lane id=":20_8_0" index="0" speed="7.98" length="23.74" shape="617.76,98.40 623.91,100.15 627.28,104.46 627.35,109.93 623.63,115.15"/>
    </edge>
    <edge id=":20_9" function="internal">
        <lane id=":20_9_0" index="0" speed="5.46" length="10.17" shape="619.63,110.15 622.02,107.81 622.50,106.14 621.08,105.13 617.76,104.80"/>
    </edge>
    <edge id=":20_10" function="internal">
        <lane id=":20_10_0" index="0" speed="13.99" length="56.70" shape="619.63,110.15 632.35,104.38 642.66,108.18 651.13,119.31 658.29,135.57"/>
    </edge>
    <edge id=":20_11" function="internal">
        <lane id=":20_11_0" index="0" speed="11.19" length="43.58" shape="621.63,112.65 630.91,109.32 637.09,114.79 640.53,125.96 641.60,139.71"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="6.51" length="9.03" shape="435.20,110.40 434.85,107.95 433.80,106.20 432.05,105.15 429.60,104.80"/>
        <lane id=":21_0_1" index="1" speed="8.00" length="14.19" shape="438.40,110.40 437.85,106.55 436.20,103.80 433.45,102.15 429.60,101.60"/>
    </edge>
    <edge id=":21_2" function="internal">
        <lane id=":21_2_0" index="0" speed="9.26" length="19.35" shape="438.40,110.40 439.15,105.15 441.40,101.40 445.15,99.15 450.40,98.40"/>
    </edge>
    <edge id=":21_3" function="internal">
        <lane id=":21_3_0" index="0" speed="6.51" length="9.03" shape="450.40,104.80 447.95,105.15 446.20,106.20 445.15,107.95 444.80,110.40"/>
    </edge>
    <edge id=":21_4" function="internal">
        <lane id=":21_4_0" index="0" speed="20.00" length="20.80" shape="450.40,104.80 429.60,104.80"/>
        <lane id=":21_4_1" index="1" speed="20.00" length="20.80" shape="450.40,101.60 429.60,101.60"/>
    </edge>
    <edge id=":21_6" function="internal">
        <lane id=":21_6_0" index="0" speed="20.00" length="20.80" shape="429.60,95.20 450.40,95.20"/>
        <lane id=":21_6_1" index="1" speed="20.00" length="20.80" shape="429.60,98.40 450.40,98.40"/>
    </edge>
    <edge id=":21_8" function="internal">
        <lane id=":21_8_0" index="0" speed="9.26" length="5.01" shape="429.60,98.40 434.56,99.11"/>
    </edge>
    <edge id=":21_9" function="internal">
        <lane id=":21_9_0" index="0" speed="9.26" length="14.34" shape="434.56,99.11 434.85,99.15 438.60,101.40 440.85,105.15 441.60,110.40"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" speed="6.51" length="9.03" shape="435.20,270.40 434.85,267.95 433.80,266.20 432.05,265.15 429.60,264.80"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" speed="20.00" length="27.72" shape="435.20,270.40 435.20,242.68"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" speed="15.55" length="27.38" shape="438.40,270.40 439.28,264.81 441.93,259.20 446.34,253.57 452.52,247.93"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" speed="13.87" length="21.66" shape="456.52,252.93 451.39,257.54 447.73,261.99 445.53,266.27 444.80,270.40"/>
    </edge>
    <edge id=":22_4" function="internal">
        <lane id=":22_4_0" index="0" speed="20.00" length="29.95" shape="456.52,252.93 450.43,257.42 443.88,261.21 436.93,263.82 429.60,264.80"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" speed="8.31" length="23.30" shape="454.52,250.43 448.73,253.24 443.55,252.61 439.83,248.96 438.40,242.68"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" speed="5.54" length="9.46" shape="444.80,242.68 445.16,245.60 446.23,247.04 448.02,246.98 450.52,245.43"/>
    </edge>
    <edge id=":22_7" function="internal">
        <lane id=":22_7_0" index="0" speed="20.00" length="27.72" shape="444.80,242.68 444.80,270.40"/>
    </edge>
    <edge id=":22_8" function="internal">
        <lane id=":22_8_0" index="0" speed="10.50" length="25.18" shape="441.60,242.68 440.85,250.96 438.60,256.87 434.85,260.42 429.60,261.60"/>
    </edge>
    <edge id=":22_9" function="internal">
        <lane id=":22_9_0" index="0" speed="8.22" length="15.04" shape="429.60,255.20 432.05,254.42 433.80,252.07 434.85,248.16 435.20,242.68"/>
    </edge>
    <edge id=":22_10" function="internal">
        <lane id=":22_10_0" index="0" speed="17.90" length="23.73" shape="429.60,255.20 435.99,254.55 440.88,252.66 445.37,249.60 450.52,245.43"/>
    </edge>
    <edge id=":22_11" function="internal">
        <lane id=":22_11_0" index="0" speed="9.26" length="19.35" shape="429.60,258.40 434.85,259.15 438.60,261.40 440.85,265.15 441.60,270.40"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" speed="6.51" length="9.03" shape="255.20,270.40 254.85,267.95 253.80,266.20 252.05,265.15 249.60,264.80"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" speed="20.00" length="20.80" shape="255.20,270.40 255.20,249.60"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" speed="9.26" length="10.42" shape="258.40,270.40 259.15,265.15 261.40,261.40 262.04,261.02"/>
    </edge>
    <edge id=":23_12" function="internal">
        <lane id=":23_12_0" index="0" speed="9.26" length="8.93" shape="262.04,261.02 265.15,259.15 270.40,258.40"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" speed="6.51" length="9.03" shape="270.40,264.80 267.95,265.15 266.20,266.20 265.15,267.95 264.80,270.40"/>
    </edge>
    <edge id=":23_4" function="internal">
        <lane id=":23_4_0" index="0" speed="20.00" length="20.80" shape="270.40,264.80 249.60,264.80"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" speed="9.26" length="19.35" shape="270.40,261.60 265.15,260.85 261.40,258.60 259.15,254.85 258.40,249.60"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" speed="6.51" length="9.03" shape="264.80,249.60 265.15,252.05 266.20,253.80 267.95,254.85 270.40,255.20"/>
    </edge>
    <edge id=":23_7" function="internal">
        <lane id=":23_7_0" index="0" speed="20.00" length="20.80" shape="264.80,249.60 264.80,270.40"/>
    </edge>
    <edge id=":23_8" function="internal">
        <lane id=":23_8_0" index="0" speed="9.26" length="10.42" shape="261.60,249.60 260.85,254.85 258.60,258.60 257.96,258.98"/>
    </edge>
    <edge id=":23_13" function="internal">
        <lane id=":23_13_0" index="0" speed="9.26" length="8.93" shape="257.96,258.98 254.85,260.85 249.60,261.60"/>
    </edge>
    <edge id=":23_9" function="internal">
        <lane id=":23_9_0" index="0" speed="6.51" length="9.03" shape="249.60,255.20 252.05,254.85 253.80,253.80 254.85,252.05 255.20,249.60"/>
    </edge>
    <edge id=":23_10" function="internal">
        <lane id=":23_10_0" index="0" speed="20.00" length="20.80" shape="249.60,255.20 270.40,255.20"/>
    </edge>
    <edge id=":23_11" function="internal">
        <lane id=":23_11_0" index="0" speed="9.26" length="19.35" shape="249.60,258.40 254.85,259.15 258.60,261.40 260.85,265.15 261.60,270.40"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" speed="6.51" length="9.03" shape="255.20,110.40 254.85,107.95 253.80,106.20 252.05,105.15 249.60,104.80"/>
        <lane id=":24_0_1" index="1" speed="8.00" length="14.19" shape="258.40,110.40 257.85,106.55 256.20,103.80 253.45,102.15 249.60,101.60"/>
    </edge>
    <edge id=":24_2" function="internal">
        <lane id=":24_2_0" index="0" speed="9.26" length="19.35" shape="258.40,110.40 259.15,105.15 261.40,101.40 265.15,99.15 270.40,98.40"/>
    </edge>
    <edge id=":24_3" function="internal">
        <lane id=":24_3_0" index="0" speed="6.51" length="9.03" shape="270.40,104.80 267.95,105.15 266.20,106.20 265.15,107.95 264.80,110.40"/>
    </edge>
    <edge id=":24_4" function="internal">
        <lane id=":24_4_0" index="0" speed="20.00" length="20.80" shape="270.40,104.80 249.60,104.80"/>
        <lane id=":24_4_1" index="1" speed="20.00" length="20.80" shape="270.40,101.60 249.60,101.60"/>
    </edge>
    <edge id=":24_6" function="internal">
        <lane id=":24_6_0" index="0" speed="20.00" length="20.80" shape="249.60,95.20 270.40,95.20"/>
        <lane id=":24_6_1" index="1" speed="20.00" length="20.80" shape="249.60,98.40 270.40,98.40"/>
    </edge>
    <edge id=":24_8" function="internal">
        <lane id=":24_8_0" index="0" speed="9.26" length="5.01" shape="249.60,98.40 254.56,99.11"/>
    </edge>
    <edge id=":24_9" function="internal">
        <lane id=":24_9_0" index="0" speed="9.26" length="14.34" shape="254.56,99.11 254.85,99.15 258.60,101.40 260.85,105.15 261.60,110.40"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="6.51" length="9.03" shape="95.20,890.40 94.85,887.95 93.80,886.20 92.05,885.15 89.60,884.80"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" speed="20.00" length="20.80" shape="95.20,890.40 95.20,869.60"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" speed="9.26" length="10.42" shape="98.40,890.40 99.15,885.15 101.40,881.40 102.04,881.02"/>
    </edge>
    <edge id=":3_12" function="internal">
        <lane id=":3_12_0" index="0" speed="9.26" length="8.93" shape="102.04,881.02 105.15,879.15 110.40,878.40"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" speed="6.51" length="9.03" shape="110.40,884.80 107.95,885.15 106.20,886.20 105.15,887.95 104.80,890.40"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" speed="20.00" length="20.80" shape="110.40,884.80 89.60,884.80"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" speed="9.26" length="19.35" shape="110.40,881.60 105.15,880.85 101.40,878.60 99.15,874.85 98.40,869.60"/>
    </edge>
    <edge id=":3_6" function="internal">
        <lane id=":3_6_0" index="0" speed="6.51" length="9.03" shape="104.80,869.60 105.15,872.05 106.20,873.80 107.95,874.85 110.40,875.20"/>
    </edge>
    <edge id=":3_7" function="internal">
        <lane id=":3_7_0" index="0" speed="20.00" length="20.80" shape="104.80,869.60 104.80,890.40"/>
    </edge>
    <edge id=":3_8" function="internal">
        <lane id=":3_8_0" index="0" speed="9.26" length="10.42" shape="101.60,869.60 100.85,874.85 98.60,878.60 97.96,878.98"/>
    </edge>
    <edge id=":3_13" function="internal">
        <lane id=":3_13_0" index="0" speed="9.26" length="8.93" shape="97.96,878.98 94.85,880.85 89.60,881.60"/>
    </edge>
    <edge id=":3_9" function="internal">
        <lane id=":3_9_0" index="0" speed="6.51" length="9.03" shape="89.60,875.20 92.05,874.85 93.80,873.80 94.85,872.05 95.20,869.60"/>
    </edge>
    <edge id=":3_10" function="internal">
        <lane id=":3_10_0" index="0" speed="20.00" length="20.80" shape="89.60,875.20 110.40,875.20"/>
    </edge>
    <edge id=":3_11" function="internal">
        <lane id=":3_11_0" index="0" speed="9.26" length="19.35" shape="89.60,878.40 94.85,879.15 98.60,881.40 100.85,885.15 101.60,890.40"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="20.00" length="20.80" shape="270.40,884.80 249.60,884.80"/>
        <lane id=":4_0_1" index="1" speed="20.00" length="20.80" shape="270.40,881.60 249.60,881.60"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="9.26" length="5.01" shape="270.40,881.60 265.44,880.89"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="9.26" length="14.34" shape="265.44,880.89 265.15,880.85 261.40,878.60 259.15,874.85 258.40,869.60"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="6.51" length="9.03" shape="264.80,869.60 265.15,872.05 266.20,873.80 267.95,874.85 270.40,875.20"/>
        <lane id=":4_3_1" index="1" speed="8.00" length="14.19" shape="261.60,869.60 262.15,873.45 263.80,876.20 266.55,877.85 270.40,878.40"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="9.26" length="19.35" shape="261.60,869.60 260.85,874.85 258.60,878.60 254.85,880.85 249.60,881.60"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="6.51" length="9.03" shape="249.60,875.20 252.05,874.85 253.80,873.80 254.85,872.05 255.20,869.60"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="20.00" length="20.80" shape="249.60,875.20 270.40,875.20"/>
        <lane id=":4_7_1" index="1" speed="20.00" length="20.80" shape="249.60,878.40 270.40,878.40"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" speed="6.51" length="9.03" shape="435.20,890.40 434.85,887.95 433.80,886.20 432.05,885.15 429.60,884.80"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" speed="20.00" length="20.80" shape="435.20,890.40 435.20,869.60"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" speed="9.26" length="10.42" shape="438.40,890.40 439.15,885.15 441.40,881.40 442.04,881.02"/>
    </edge>
    <edge id=":5_12" function="internal">
        <lane id=":5_12_0" index="0" speed="9.26" length="8.93" shape="442.04,881.02 445.15,879.15 450.40,878.40"/>
    </edge>
    <edge id=":5_3" function="internal">
        <lane id=":5_3_0" index="0" speed="6.51" length="9.03" shape="450.40,884.80 447.95,885.15 446.20,886.20 445.15,887.95 444.80,890.40"/>
    </edge>
    <edge id=":5_4" function="internal">
        <lane id=":5_4_0" index="0" speed="20.00" length="20.80" shape="450.40,884.80 429.60,884.80"/>
    </edge>
    <edge id=":5_5" function="internal">
        <lane id=":5_5_0" index="0" speed="9.26" length="19.35" shape="450.40,881.60 445.15,880.85 441.40,878.60 439.15,874.85 438.40,869.60"/>
    </edge>
    <edge id=":5_6" function="internal">
        <lane id=":5_6_0" index="0" speed="6.51" length="9.03" shape="444.80,869.60 445.15,872.05 446.20,873.80 447.95,874.85 450.40,875.20"/>
    </edge>
    <edge id=":5_7" function="internal">
        <lane id=":5_7_0" index="0" speed="20.00" length="20.80" shape="444.80,869.60 444.80,890.40"/>
    </edge>
    <edge id=":5_8" function="internal">
        <lane id=":5_8_0" index="0" speed="9.26" length="10.42" shape="441.60,869.60 440.85,874.85 438.60,878.60 437.96,878.98"/>
    </edge>
    <edge id=":5_13" function="internal">
        <lane id=":5_13_0" index="0" speed="9.26" length="8.93" shape="437.96,878.98 434.85,880.85 429.60,881.60"/>
    </edge>
    <edge id=":5_9" function="internal">
        <lane id=":5_9_0" index="0" speed="6.51" length="9.03" shape="429.60,875.20 432.05,874.85 433.80,873.80 434.85,872.05 435.20,869.60"/>
    </edge>
    <edge id=":5_10" function="internal">
        <lane id=":5_10_0" index="0" speed="20.00" length="20.80" shape="429.60,875.20 450.40,875.20"/>
    </edge>
    <edge id=":5_11" function="internal">
        <lane id=":5_11_0" index="0" speed="9.26" length="19.35" shape="429.60,878.40 434.85,879.15 438.60,881.40 440.85,885.15 441.60,890.40"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="6.51" length="9.03" shape="635.20,890.40 634.85,887.95 633.80,886.20 632.05,885.15 629.60,884.80"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="20.00" length="20.80" shape="635.20,890.40 635.20,869.60"/>
        <lane id=":6_1_1" index="1" speed="20.00" length="20.80" shape="638.40,890.40 638.40,869.60"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="20.00" length="20.80" shape="644.80,869.60 644.80,890.40"/>
        <lane id=":6_3_1" index="1" speed="20.00" length="20.80" shape="641.60,869.60 641.60,890.40"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="9.26" length="5.01" shape="641.60,869.60 640.89,874.56"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="9.26" length="14.34" shape="640.89,874.56 640.85,874.85 638.60,878.60 634.85,880.85 629.60,881.60"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="6.51" length="9.03" shape="629.60,875.20 632.05,874.85 633.80,873.80 634.85,872.05 635.20,869.60"/>
        <lane id=":6_6_1" index="1" speed="8.00" length="14.19" shape="629.60,878.40 633.45,877.85 636.20,876.20 637.85,873.45 638.40,869.60"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" speed="9.26" length="19.35" shape="629.60,878.40 634.85,879.15 638.60,881.40 640.85,885.15 641.60,890.40"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="6.51" length="9.03" shape="835.20,770.40 834.85,767.95 833.80,766.20 832.05,765.15 829.60,764.80"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" speed="20.00" length="20.80" shape="835.20,770.40 835.20,749.60"/>
        <lane id=":7_1_1" index="1" speed="20.00" length="20.80" shape="838.40,770.40 838.40,749.60"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" speed="20.00" length="20.80" shape="844.80,749.60 844.80,770.40"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" speed="9.26" length="5.01" shape="841.60,749.60 840.89,754.56"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" speed="9.26" length="14.34" shape="840.89,754.56 840.85,754.85 838.60,758.60 834.85,760.85 829.60,761.60"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" speed="6.51" length="9.03" shape="829.60,755.20 832.05,754.85 833.80,753.80 834.85,752.05 835.20,749.60"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" speed="9.26" length="19.35" shape="829.60,758.40 834.85,759.15 838.60,761.40 840.85,765.15 841.60,770.40"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="6.51" length="9.03" shape="635.20,770.40 634.85,767.95 633.80,766.20 632.05,765.15 629.60,764.80"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="20.00" length="20.80" shape="635.20,770.40 635.20,749.60"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" speed="9.26" length="19.35" shape="638.40,770.40 639.15,765.15 641.40,761.40 645.15,759.15 650.40,758.40"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" speed="6.51" length="9.03" shape="650.40,764.80 647.95,765.15 646.20,766.20 645.15,767.95 644.80,770.40"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" speed="20.00" length="20.80" shape="650.40,764.80 629.60,764.80"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" speed="9.26" length="19.35" shape="650.40,761.60 645.15,760.85 641.40,758.60 639.15,754.85 638.40,749.60"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" speed="6.51" length="9.03" shape="644.80,749.60 645.15,752.05 646.20,753.80 647.95,754.85 650.40,755.20"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" speed="20.00" length="20.80" shape="644.80,749.60 644.80,770.40"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" speed="9.26" length="19.35" shape="641.60,749.60 640.85,754.85 638.60,758.60 634.85,760.85 629.60,761.60"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" speed="6.51" length="9.03" shape="629.60,755.20 632.05,754.85 633.80,753.80 634.85,752.05 635.20,749.60"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" speed="20.00" length="20.80" shape="629.60,755.20 650.40,755.20"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" speed="9.26" length="19.35" shape="629.60,758.40 634.85,759.15 638.60,761.40 640.85,765.15 641.60,770.40"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" speed="20.00" length="20.80" shape="435.20,770.40 435.20,749.60"/>
        <lane id=":9_0_1" index="1" speed="20.00" length="20.80" shape="438.40,770.40 438.40,749.60"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" speed="9.26" length="5.01" shape="438.40,770.40 439.11,765.44"/>
    </edge>
    <edge id=":9_9" function="internal">
        <lane id=":9_9_0" index="0" speed="9.26" length="14.34" shape="439.11,765.44 439.15,765.15 441.40,761.40 445.15,759.15 450.40,758.40"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" speed="6.51" length="9.03" shape="450.40,764.80 447.95,765.15 446.20,766.20 445.15,767.95 444.80,770.40"/>
        <lane id=":9_3_1" index="1" speed="8.00" length="14.19" shape="450.40,761.60 446.55,762.15 443.80,763.80 442.15,766.55 441.60,770.40"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" speed="9.26" length="19.35" shape="450.40,761.60 445.15,760.85 441.40,758.60 439.15,754.85 438.40,749.60"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" speed="6.51" length="9.03" shape="444.80,749.60 445.15,752.05 446.20,753.80 447.95,754.85 450.40,755.20"/>
    </edge>
    <edge id=":9_7" function="internal">
        <lane id=":9_7_0" index="0" speed="20.00" length="20.80" shape="444.80,749.60 444.80,770.40"/>
        <lane id=":9_7_1" index="1" speed="20.00" length="20.80" shape="441.60,749.60 441.60,770.40"/>
    </edge>

    <edge id="10_11" from="10" to="11" priority="-1" length="180.00">
        <lane id="10_11_0" index="0" speed="20.00" length="180.00" shape="429.60,644.80 270.40,644.80"/>
        <lane id="10_11_1" index="1" speed="20.00" length="180.00" shape="429.60,641.60 270.40,641.60"/>
    </edge>
    <edge id="10_15" from="10" to="15" priority="-1" length="260.00">
        <lane id="10_15_0" index="0" speed="20.00" length="260.00" shape="435.20,624.70 435.20,390.40"/>
        <lane id="10_15_1" index="1" speed="20.00" length="260.00" shape="438.40,624.70 438.40,390.40"/>
    </edge>
    <edge id="10_16" from="10" to="16" priority="-1" length="200.00">
        <lane id="10_16_0" index="0" speed="20.00" length="200.00" shape="467.11,635.20 629.60,635.20"/>
        <lane id="10_16_1" index="1" speed="20.00" length="200.00" shape="467.11,638.40 629.60,638.40"/>
    </edge>
    <edge id="10_17" from="10" to="17" priority="-1" length="233.24">
        <lane id="10_17_0" index="0" speed="20.00" length="233.24" shape="460.77,621.94 624.41,523.76"/>
        <lane id="10_17_1" index="1" speed="20.00" length="233.24" shape="462.42,624.68 626.05,526.50"/>
    </edge>
    <edge id="10_9" from="10" to="9" priority="-1" length="120.00">
        <lane id="10_9_0" index="0" speed="20.00" length="120.00" shape="444.80,650.40 444.80,749.60"/>
        <lane id="10_9_1" index="1" speed="20.00" length="120.00" shape="441.60,650.40 441.60,749.60"/>
    </edge>
    <edge id="11_10" from="11" to="10" priority="-1" length="180.00">
        <lane id="11_10_0" index="0" speed="20.00" length="180.00" shape="270.40,635.20 429.60,635.20"/>
        <lane id="11_10_1" index="1" speed="20.00" length="180.00" shape="270.40,638.40 429.60,638.40"/>
    </edge>
    <edge id="11_12" from="11" to="12" priority="-1" length="160.00">
        <lane id="11_12_0" index="0" speed="20.00" length="160.00" shape="249.60,644.80 110.40,644.80"/>
        <lane id="11_12_1" index="1" speed="20.00" length="160.00" shape="249.60,641.60 110.40,641.60"/>
    </edge>
    <edge id="11_14" from="11" to="14" priority="-1" length="260.00">
        <lane id="11_14_0" index="0" speed="20.00" length="260.00" shape="255.20,629.60 255.20,390.40"/>
        <lane id="11_14_1" index="1" speed="20.00" length="260.00" shape="258.40,629.60 258.40,390.40"/>
    </edge>
    <edge id="11_4" from="11" to="4" priority="-1" length="240.00">
        <lane id="11_4_0" index="0" speed="20.00" length="240.00" shape="264.80,650.40 264.80,869.60"/>
        <lane id="11_4_1" index="1" speed="20.00" length="240.00" shape="261.60,650.40 261.60,869.60"/>
    </edge>
    <edge id="12_11" from="12" to="11" priority="-1" length="160.00">
        <lane id="12_11_0" index="0" speed="20.00" length="160.00" shape="110.40,635.20 249.60,635.20"/>
        <lane id="12_11_1" index="1" speed="20.00" length="160.00" shape="110.40,638.40 249.60,638.40"/>
    </edge>
    <edge id="12_13" from="12" to="13" priority="-1" length="540.00">
        <lane id="12_13_0" index="0" speed="20.00" length="540.00" shape="95.20,629.60 95.20,110.40"/>
        <lane id="12_13_1" index="1" speed="20.00" length="540.00" shape="98.40,629.60 98.40,110.40"/>
    </edge>
    <edge id="12_3" from="12" to="3" priority="-1" length="240.00">
        <lane id="12_3_0" index="0" speed="20.00" length="240.00" shape="104.80,650.40 104.80,869.60"/>
        <lane id="12_3_1" index="1" speed="20.00" length="240.00" shape="101.60,650.40 101.60,869.60"/>
    </edge>
    <edge id="13_12" from="13" to="12" priority="-1" length="540.00">
        <lane id="13_12_0" index="0" speed="20.00" length="540.00" shape="104.80,110.40 104.80,629.60"/>
        <lane id="13_12_1" index="1" speed="20.00" length="540.00" shape="101.60,110.40 101.60,629.60"/>
    </edge>
    <edge id="13_24" from="13" to="24" priority="-1" length="160.00">
        <lane id="13_24_0" index="0" speed="20.00" length="160.00" shape="110.40,95.20 249.60,95.20"/>
        <lane id="13_24_1" index="1" speed="20.00" length="160.00" shape="110.40,98.40 249.60,98.40"/>
    </edge>
    <edge id="13_e13" from="13" to="e13" priority="-1" length="1000.00">
        <lane id="13_e13_0" index="0" speed="20.00" length="1000.00" shape="89.60,104.80 -900.00,104.80"/>
        <lane id="13_e13_1" index="1" speed="20.00" length="1000.00" shape="89.60,101.60 -900.00,101.60"/>
    </edge>
    <edge id="14_11" from="14" to="11" priority="-1" length="260.00">
        <lane id="14_11_0" index="0" speed="20.00" length="260.00" shape="264.80,390.40 264.80,629.60"/>
        <lane id="14_11_1" index="1" speed="20.00" length="260.00" shape="261.60,390.40 261.60,629.60"/>
    </edge>
    <edge id="14_15" from="14" to="15" priority="-1" length="180.00">
        <lane id="14_15_0" index="0" speed="20.00" length="180.00" shape="270.40,375.20 429.60,375.20"/>
        <lane id="14_15_1" index="1" speed="20.00" length="180.00" shape="270.40,378.40 429.60,378.40"/>
    </edge>
    <edge id="14_23" from="14" to="23" priority="-1" length="120.00">
        <lane id="14_23_0" index="0" speed="20.00" length="120.00" shape="255.20,369.60 255.20,270.40"/>
        <lane id="14_23_1" index="1" speed="20.00" length="120.00" shape="258.40,369.60 258.40,270.40"/>
    </edge>
    <edge id="15_10" from="15" to="10" priority="-1" length="260.00">
        <lane id="15_10_0" index="0" speed="20.00" length="260.00" shape="444.80,390.40 444.80,624.70"/>
        <lane id="15_10_1" index="1" speed="20.00" length="260.00" shape="441.60,390.40 441.60,624.70"/>
    </edge>
    <edge id="15_14" from="15" to="14" priority="-1" length="180.00">
        <lane id="15_14_0" index="0" speed="20.00" length="180.00" shape="429.60,384.80 270.40,384.80"/>
        <lane id="15_14_1" index="1" speed="20.00" length="180.00" shape="429.60,381.60 270.40,381.60"/>
    </edge>
    <edge id="15_19" from="15" to="19" priority="-1" length="200.00">
        <lane id="15_19_0" index="0" speed="20.00" length="200.00" shape="450.40,375.20 629.60,375.20"/>
        <lane id="15_19_1" index="1" speed="20.00" length="200.00" shape="450.40,378.40 629.60,378.40"/>
    </edge>
    <edge id="15_22" from="15" to="22" priority="-1" length="120.00">
        <lane id="15_22_0" index="0" speed="20.00" length="120.00" shape="435.20,369.60 435.20,270.40"/>
        <lane id="15_22_1" index="1" speed="20.00" length="120.00" shape="438.40,369.60 438.40,270.40"/>
    </edge>
    <edge id="16_10" from="16" to="10" priority="-1" length="200.00">
        <lane id="16_10_0" index="0" speed="20.00" length="200.00" shape="629.60,644.80 467.11,644.80"/>
        <lane id="16_10_1" index="1" speed="20.00" length="200.00" shape="629.60,641.60 467.11,641.60"/>
    </edge>
    <edge id="16_17" from="16" to="17" priority="-1" length="120.00">
        <lane id="16_17_0" index="0" speed="20.00" length="120.00" shape="635.20,629.60 635.20,535.30"/>
        <lane id="16_17_1" index="1" speed="20.00" length="120.00" shape="638.40,629.60 638.40,535.30"/>
    </edge>
    <edge id="16_18" from="16" to="18" priority="-1" length="200.00">
        <lane id="16_18_0" index="0" speed="20.00" length="200.00" shape="650.40,635.20 826.80,635.20"/>
        <lane id="16_18_1" index="1" speed="20.00" length="200.00" shape="650.40,638.40 826.80,638.40"/>
    </edge>
    <edge id="16_8" from="16" to="8" priority="-1" length="120.00">
        <lane id="16_8_0" index="0" speed="20.00" length="120.00" shape="644.80,650.40 644.80,749.60"/>
        <lane id="16_8_1" index="1" speed="20.00" length="120.00" shape="641.60,650.40 641.60,749.60"/>
    </edge>
    <edge id="17_10" from="17" to="10" priority="-1" length="233.24">
        <lane id="17_10_0" index="0" speed="20.00" length="233.24" shape="629.35,531.99 465.71,630.17"/>
        <lane id="17_10_1" index="1" speed="20.00" length="233.24" shape="627.70,529.25 464.07,627.43"/>
    </edge>
    <edge id="17_16" from="17" to="16" priority="-1" length="120.00">
        <lane id="17_16_0" index="0" speed="20.00" length="120.00" shape="644.80,535.30 644.80,629.60"/>
        <lane id="17_16_1" index="1" speed="20.00" length="120.00" shape="641.60,535.30 641.60,629.60"/>
    </edge>
    <edge id="17_19" from="17" to="19" priority="-1" length="140.00">
        <lane id="17_19_0" index="0" speed="20.00" length="140.00" shape="635.20,512.38 635.20,390.40"/>
        <lane id="17_19_1" index="1" speed="20.00" length="140.00" shape="638.40,512.38 638.40,390.40"/>
    </edge>
    <edge id="18_16" from="18" to="16" priority="-1" length="200.00">
        <lane id="18_16_0" index="0" speed="20.00" length="200.00" shape="826.80,644.80 650.40,644.80"/>
        <lane id="18_16_1" index="1" speed="20.00" length="200.00" shape="826.80,641.60 650.40,641.60"/>
    </edge>
    <edge id="18_20" from="18" to="20" priority="-1" length="575.85">
        <lane id="18_20_0" index="0" speed="20.00" length="575.85" shape="830.92,629.29 649.29,138.90"/>
        <lane id="18_20_1" index="1" speed="20.00" length="575.85" shape="833.92,628.18 652.29,137.79"/>
    </edge>
    <edge id="18_7" from="18" to="7" priority="-1" length="120.00">
        <lane id="18_7_0" index="0" speed="20.00" length="120.00" shape="844.80,650.40 844.80,749.60"/>
        <lane id="18_7_1" index="1" speed="20.00" length="120.00" shape="841.60,650.40 841.60,749.60"/>
    </edge>
    <edge id="19_15" from="19" to="15" priority="-1" length="200.00">
        <lane id="19_15_0" index="0" speed="20.00" length="200.00" shape="629.60,384.80 450.40,384.80"/>
        <lane id="19_15_1" index="1" speed="20.00" length="200.00" shape="629.60,381.60 450.40,381.60"/>
    </edge>
    <edge id="19_17" from="19" to="17" priority="-1" length="140.00">
        <lane id="19_17_0" index="0" speed="20.00" length="140.00" shape="644.80,390.40 644.80,512.38"/>
        <lane id="19_17_1" index="1" speed="20.00" length="140.00" shape="641.60,390.40 641.60,512.38"/>
    </edge>
    <edge id="19_20" from="19" to="20" priority="-1" length="280.00">
        <lane id="19_20_0" index="0" speed="20.00" length="280.00" shape="635.20,369.60 635.20,139.71"/>
        <lane id="19_20_1" index="1" speed="20.00" length="280.00" shape="638.40,369.60 638.40,139.71"/>
    </edge>
    <edge id="1_2" from="1" to="2" priority="-1" length="540.00">
        <lane id="1_2_0" index="0" speed="20.00" length="540.00" shape="110.40,1015.20 629.60,1015.20"/>
        <lane id="1_2_1" index="1" speed="20.00" length="540.00" shape="110.40,1018.40 629.60,1018.40"/>
    </edge>
    <edge id="1_3" from="1" to="3" priority="-1" length="140.00">
        <lane id="1_3_0" index="0" speed="20.00" length="140.00" shape="95.20,1009.60 95.20,890.40"/>
        <lane id="1_3_1" index="1" speed="20.00" length="140.00" shape="98.40,1009.60 98.40,890.40"/>
    </edge>
    <edge id="1_e1" from="1" to="e1" priority="-1" length="1000.00">
        <lane id="1_e1_0" index="0" speed="20.00" length="1000.00" shape="89.60,1024.80 -900.00,1024.80"/>
        <lane id="1_e1_1" index="1" speed="20.00" length="1000.00" shape="89.60,1021.60 -900.00,1021.60"/>
    </edge>
    <edge id="20_18" from="20" to="18" priority="-1" length="575.85">
        <lane id="20_18_0" index="0" speed="20.00" length="575.85" shape="658.29,135.57 839.92,625.96"/>
        <lane id="20_18_1" index="1" speed="20.00" length="575.85" shape="655.29,136.68 836.92,627.07"/>
    </edge>
    <edge id="20_19" from="20" to="19" priority="-1" length="280.00">
        <lane id="20_19_0" index="0" speed="20.00" length="280.00" shape="644.80,139.71 644.80,369.60"/>
        <lane id="20_19_1" index="1" speed="20.00" length="280.00" shape="641.60,139.71 641.60,369.60"/>
    </edge>
    <edge id="20_21" from="20" to="21" priority="-1" length="200.00">
        <lane id="20_21_0" index="0" speed="20.00" length="200.00" shape="617.76,104.80 450.40,104.80"/>
        <lane id="20_21_1" index="1" speed="20.00" length="200.00" shape="617.76,101.60 450.40,101.60"/>
    </edge>
    <edge id="20_22" from="20" to="22" priority="-1" length="256.12">
        <lane id="20_22_0" index="0" speed="20.00" length="256.12" shape="625.63,117.64 456.52,252.93"/>
        <lane id="20_22_1" index="1" speed="20.00" length="256.12" shape="623.63,115.15 454.52,250.43"/>
    </edge>
    <edge id="21_20" from="21" to="20" priority="-1" length="200.00">
        <lane id="21_20_0" index="0" speed="20.00" length="200.00" shape="450.40,95.20 617.76,95.20"/>
        <lane id="21_20_1" index="1" speed="20.00" length="200.00" shape="450.40,98.40 617.76,98.40"/>
    </edge>
    <edge id="21_22" from="21" to="22" priority="-1" length="160.00">
        <lane id="21_22_0" index="0" speed="20.00" length="160.00" shape="444.80,110.40 444.80,242.68"/>
        <lane id="21_22_1" index="1" speed="20.00" length="160.00" shape="441.60,110.40 441.60,242.68"/>
    </edge>
    <edge id="21_24" from="21" to="24" priority="-1" length="180.00">
        <lane id="21_24_0" index="0" speed="20.00" length="180.00" shape="429.60,104.80 270.40,104.80"/>
        <lane id="21_24_1" index="1" speed="20.00" length="180.00" shape="429.60,101.60 270.40,101.60"/>
    </edge>
    <edge id="22_15" from="22" to="15" priority="-1" length="120.00">
        <lane id="22_15_0" index="0" speed="20.00" length="120.00" shape="444.80,270.40 444.80,369.60"/>
        <lane id="22_15_1" index="1" speed="20.00" length="120.00" shape="441.60,270.40 441.60,369.60"/>
    </edge>
    <edge id="22_20" from="22" to="20" priority="-1" length="256.12">
        <lane id="22_20_0" index="0" speed="20.00" length="256.12" shape="450.52,245.43 619.63,110.15"/>
        <lane id="22_20_1" index="1" speed="20.00" length="256.12" shape="452.52,247.93 621.63,112.65"/>
    </edge>
    <edge id="22_21" from="22" to="21" priority="-1" length="160.00">
        <lane id="22_21_0" index="0" speed="20.00" length="160.00" shape="435.20,242.68 435.20,110.40"/>
        <lane id="22_21_1" index="1" speed="20.00" length="160.00" shape="438.40,242.68 438.40,110.40"/>
    </edge>
    <edge id="22_23" from="22" to="23" priority="-1" length="180.00">
        <lane id="22_23_0" index="0" speed="20.00" length="180.00" shape="429.60,264.80 270.40,264.80"/>
        <lane id="22_23_1" index="1" speed="20.00" length="180.00" shape="429.60,261.60 270.40,261.60"/>
    </edge>
    <edge id="23_14" from="23" to="14" priority="-1" length="120.00">
        <lane id="23_14_0" index="0" speed="20.00" length="120.00" shape="264.80,270.40 264.80,369.60"/>
        <lane id="23_14_1" index="1" speed="20.00" length="120.00" shape="261.60,270.40 261.60,369.60"/>
    </edge>
    <edge id="23_22" from="23" to="22" priority="-1" length="180.00">
        <lane id="23_22_0" index="0" speed="20.00" length="180.00" shape="270.40,255.20 429.60,255.20"/>
        <lane id="23_22_1" index="1" speed="20.00" length="180.00" shape="270.40,258.40 429.60,258.40"/>
    </edge>
    <edge id="23_24" from="23" to="24" priority="-1" length="160.00">
        <lane id="23_24_0" index="0" speed="20.00" length="160.00" shape="255.20,249.60 255.20,110.40"/>
        <lane id="23_24_1" index="1" speed="20.00" length="160.00" shape="258.40,249.60 258.40,110.40"/>
    </edge>
    <edge id="23_e23" from="23" to="e23" priority="-1" length="1000.00">
        <lane id="23_e23_0" index="0" speed="20.00" length="1000.00" shape="249.60,264.80 -740.00,264.80"/>
        <lane id="23_e23_1" index="1" speed="20.00" length="1000.00" shape="249.60,261.60 -740.00,261.60"/>
    </edge>
    <edge id="24_13" from="24" to="13" priority="-1" length="160.00">
        <lane id="24_13_0" index="0" speed="20.00" length="160.00" shape="249.60,104.80 110.40,104.80"/>
        <lane id="24_13_1" index="1" speed="20.00" length="160.00" shape="249.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="24_21" from="24" to="21" priority="-1" length="180.00">
        <lane id="24_21_0" index="0" speed="20.00" length="180.00" shape="270.40,95.20 429.60,95.20"/>
        <lane id="24_21_1" index="1" speed="20.00" length="180.00" shape="270.40,98.40 429.60,98.40"/>
    </edge>
    <edge id="24_23" from="24" to="23" priority="-1" length="160.00">
        <lane id="24_23_0" index="0" speed="20.00" length="160.00" shape="264.80,110.40 264.80,249.60"/>
        <lane id="24_23_1" index="1" speed="20.00" length="160.00" shape="261.60,110.40 261.60,249.60"/>
    </edge>
    <edge id="2_1" from="2" to="1" priority="-1" length="540.00">
        <lane id="2_1_0" index="0" speed="20.00" length="540.00" shape="629.60,1024.80 110.40,1024.80"/>
        <lane id="2_1_1" index="1" speed="20.00" length="540.00" shape="629.60,1021.60 110.40,1021.60"/>
    </edge>
    <edge id="2_6" from="2" to="6" priority="-1" length="140.00">
        <lane id="2_6_0" index="0" speed="20.00" length="140.00" shape="635.20,1009.60 635.20,890.40"/>
        <lane id="2_6_1" index="1" speed="20.00" length="140.00" shape="638.40,1009.60 638.40,890.40"/>
    </edge>
    <edge id="2_e2" from="2" to="e2" priority="-1" length="1000.00">
        <lane id="2_e2_0" index="0" speed="20.00" length="1000.00" shape="650.40,1015.20 1640.00,1015.20"/>
        <lane id="2_e2_1" index="1" speed="20.00" length="1000.00" shape="650.40,1018.40 1640.00,1018.40"/>
    </edge>
    <edge id="3_1" from="3" to="1" priority="-1" length="140.00">
        <lane id="3_1_0" index="0" speed="20.00" length="140.00" shape="104.80,890.40 104.80,1009.60"/>
        <lane id="3_1_1" index="1" speed="20.00" length="140.00" shape="101.60,890.40 101.60,1009.60"/>
    </edge>
    <edge id="3_12" from="3" to="12" priority="-1" length="240.00">
        <lane id="3_12_0" index="0" speed="20.00" length="240.00" shape="95.20,869.60 95.20,650.40"/>
        <lane id="3_12_1" index="1" speed="20.00" length="240.00" shape="98.40,869.60 98.40,650.40"/>
    </edge>
    <edge id="3_4" from="3" to="4" priority="-1" length="160.00">
        <lane id="3_4_0" index="0" speed="20.00" length="160.00" shape="110.40,875.20 249.60,875.20"/>
        <lane id="3_4_1" index="1" speed="20.00" length="160.00" shape="110.40,878.40 249.60,878.40"/>
    </edge>
    <edge id="3_e3" from="3" to="e3" priority="-1" length="1000.00">
        <lane id="3_e3_0" index="0" speed="20.00" length="1000.00" shape="89.60,884.80 -900.00,884.80"/>
        <lane id="3_e3_1" index="1" speed="20.00" length="1000.00" shape="89.60,881.60 -900.00,881.60"/>
    </edge>
    <edge id="4_11" from="4" to="11" priority="-1" length="240.00">
        <lane id="4_11_0" index="0" speed="20.00" length="240.00" shape="255.20,869.60 255.20,650.40"/>
        <lane id="4_11_1" index="1" speed="20.00" length="240.00" shape="258.40,869.60 258.40,650.40"/>
    </edge>
    <edge id="4_3" from="4" to="3" priority="-1" length="160.00">
        <lane id="4_3_0" index="0" speed="20.00" length="160.00" shape="249.60,884.80 110.40,884.80"/>
        <lane id="4_3_1" index="1" speed="20.00" length="160.00" shape="249.60,881.60 110.40,881.60"/>
    </edge>
    <edge id="4_5" from="4" to="5" priority="-1" length="180.00">
        <lane id="4_5_0" index="0" speed="20.00" length="180.00" shape="270.40,875.20 429.60,875.20"/>
        <lane id="4_5_1" index="1" speed="20.00" length="180.00" shape="270.40,878.40 429.60,878.40"/>
    </edge>
    <edge id="5_4" from="5" to="4" priority="-1" length="180.00">
        <lane id="5_4_0" index="0" speed="20.00" length="180.00" shape="429.60,884.80 270.40,884.80"/>
        <lane id="5_4_1" index="1" speed="20.00" length="180.00" shape="429.60,881.60 270.40,881.60"/>
    </edge>
    <edge id="5_6" from="5" to="6" priority="-1" length="200.00">
        <lane id="5_6_0" index="0" speed="20.00" length="200.00" shape="450.40,875.20 629.60,875.20"/>
        <lane id="5_6_1" index="1" speed="20.00" length="200.00" shape="450.40,878.40 629.60,878.40"/>
    </edge>
    <edge id="5_9" from="5" to="9" priority="-1" length="120.00">
        <lane id="5_9_0" index="0" speed="20.00" length="120.00" shape="435.20,869.60 435.20,770.40"/>
        <lane id="5_9_1" index="1" speed="20.00" length="120.00" shape="438.40,869.60 438.40,770.40"/>
    </edge>
    <edge id="5_e5" from="5" to="e5" priority="-1" length="1000.00">
        <lane id="5_e5_0" index="0" speed="20.00" length="1000.00" shape="444.80,890.40 444.80,1880.00"/>
        <lane id="5_e5_1" index="1" speed="20.00" length="1000.00" shape="441.60,890.40 441.60,1880.00"/>
    </edge>
    <edge id="6_2" from="6" to="2" priority="-1" length="140.00">
        <lane id="6_2_0" index="0" speed="20.00" length="140.00" shape="644.80,890.40 644.80,1009.60"/>
        <lane id="6_2_1" index="1" speed="20.00" length="140.00" shape="641.60,890.40 641.60,1009.60"/>
    </edge>
    <edge id="6_5" from="6" to="5" priority="-1" length="200.00">
        <lane id="6_5_0" index="0" speed="20.00" length="200.00" shape="629.60,884.80 450.40,884.80"/>
        <lane id="6_5_1" index="1" speed="20.00" length="200.00" shape="629.60,881.60 450.40,881.60"/>
    </edge>
    <edge id="6_8" from="6" to="8" priority="-1" length="120.00">
        <lane id="6_8_0" index="0" speed="20.00" length="120.00" shape="635.20,869.60 635.20,770.40"/>
        <lane id="6_8_1" index="1" speed="20.00" length="120.00" shape="638.40,869.60 638.40,770.40"/>
    </edge>
    <edge id="7_18" from="7" to="18" priority="-1" length="120.00">
        <lane id="7_18_0" index="0" speed="20.00" length="120.00" shape="835.20,749.60 835.20,650.40"/>
        <lane id="7_18_1" index="1" speed="20.00" length="120.00" shape="838.40,749.60 838.40,650.40"/>
    </edge>
    <edge id="7_8" from="7" to="8" priority="-1" length="200.00">
        <lane id="7_8_0" index="0" speed="20.00" length="200.00" shape="829.60,764.80 650.40,764.80"/>
        <lane id="7_8_1" index="1" speed="20.00" length="200.00" shape="829.60,761.60 650.40,761.60"/>
    </edge>
    <edge id="7_e7" from="7" to="e7" priority="-1" length="1000.00">
        <lane id="7_e7_0" index="0" speed="20.00" length="1000.00" shape="844.80,770.40 844.80,1760.00"/>
        <lane id="7_e7_1" index="1" speed="20.00" length="1000.00" shape="841.60,770.40 841.60,1760.00"/>
    </edge>
    <edge id="8_16" from="8" to="16" priority="-1" length="120.00">
        <lane id="8_16_0" index="0" speed="20.00" length="120.00" shape="635.20,749.60 635.20,650.40"/>
        <lane id="8_16_1" index="1" speed="20.00" length="120.00" shape="638.40,749.60 638.40,650.40"/>
    </edge>
    <edge id="8_6" from="8" to="6" priority="-1" length="120.00">
        <lane id="8_6_0" index="0" speed="20.00" length="120.00" shape="644.80,770.40 644.80,869.60"/>
        <lane id="8_6_1" index="1" speed="20.00" length="120.00" shape="641.60,770.40 641.60,869.60"/>
    </edge>
    <edge id="8_7" from="8" to="7" priority="-1" length="200.00">
        <lane id="8_7_0" index="0" speed="20.00" length="200.00" shape="650.40,755.20 829.60,755.20"/>
        <lane id="8_7_1" index="1" speed="20.00" length="200.00" shape="650.40,758.40 829.60,758.40"/>
    </edge>
    <edge id="8_9" from="8" to="9" priority="-1" length="200.00">
        <lane id="8_9_0" index="0" speed="20.00" length="200.00" shape="629.60,764.80 450.40,764.80"/>
        <lane id="8_9_1" index="1" speed="20.00" length="200.00" shape="629.60,761.60 450.40,761.60"/>
    </edge>
    <edge id="9_10" from="9" to="10" priority="-1" length="120.00">
        <lane id="9_10_0" index="0" speed="20.00" length="120.00" shape="435.20,749.60 435.20,650.40"/>
        <lane id="9_10_1" index="1" speed="20.00" length="120.00" shape="438.40,749.60 438.40,650.40"/>
    </edge>
    <edge id="9_5" from="9" to="5" priority="-1" length="120.00">
        <lane id="9_5_0" index="0" speed="20.00" length="120.00" shape="444.80,770.40 444.80,869.60"/>
        <lane id="9_5_1" index="1" speed="20.00" length="120.00" shape="441.60,770.40 441.60,869.60"/>
    </edge>
    <edge id="9_8" from="9" to="8" priority="-1" length="200.00">
        <lane id="9_8_0" index="0" speed="20.00" length="200.00" shape="450.40,755.20 629.60,755.20"/>
        <lane id="9_8_1" index="1" speed="20.00" length="200.00" shape="450.40,758.40 629.60,758.40"/>
    </edge>
    <edge id="e13_13" from="e13" to="13" priority="-1" length="1000.00">
        <lane id="e13_13_0" index="0" speed="20.00" length="1000.00" shape="-900.00,95.20 89.60,95.20"/>
        <lane id="e13_13_1" index="1" speed="20.00" length="1000.00" shape="-900.00,98.40 89.60,98.40"/>
    </edge>
    <edge id="e1_1" from="e1" to="1" priority="-1" length="1000.00">
        <lane id="e1_1_0" index="0" speed="20.00" length="1000.00" shape="-900.00,1015.20 89.60,1015.20"/>
        <lane id="e1_1_1" index="1" speed="20.00" length="1000.00" shape="-900.00,1018.40 89.60,1018.40"/>
    </edge>
    <edge id="e23_23" from="e23" to="23" priority="-1" length="1000.00">
        <lane id="e23_23_0" index="0" speed="20.00" length="1000.00" shape="-740.00,255.20 249.60,255.20"/>
        <lane id="e23_23_1" index="1" speed="20.00" length="1000.00" shape="-740.00,258.40 249.60,258.40"/>
    </edge>
    <edge id="e2_2" from="e2" to="2" priority="-1" length="1000.00">
        <lane id="e2_2_0" index="0" speed="20.00" length="1000.00" shape="1640.00,1024.80 650.40,1024.80"/>
        <lane id="e2_2_1" index="1" speed="20.00" length="1000.00" shape="1640.00,1021.60 650.40,1021.60"/>
    </edge>
    <edge id="e3_3" from="e3" to="3" priority="-1" length="1000.00">
        <lane id="e3_3_0" index="0" speed="20.00" length="1000.00" shape="-900.00,875.20 89.60,875.20"/>
        <lane id="e3_3_1" index="1" speed="20.00" length="1000.00" shape="-900.00,878.40 89.60,878.40"/>
    </edge>
    <edge id="e5_5" from="e5" to="5" priority="-1" length="1000.00">
        <lane id="e5_5_0" index="0" speed="20.00" length="1000.00" shape="435.20,1880.00 435.20,890.40"/>
        <lane id="e5_5_1" index="1" speed="20.00" length="1000.00" shape="438.40,1880.00 438.40,890.40"/>
    </edge>
    <edge id="e7_7" from="e7" to="7" priority="-1" length="1000.00">
        <lane id="e7_7_0" index="0" speed="20.00" length="1000.00" shape="835.20,1760.00 835.20,770.40"/>
        <lane id="e7_7_1" index="1" speed="20.00" length="1000.00" shape="838.40,1760.00 838.40,770.40"/>
    </edge>

    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrrGGrrrrrrrrrrGGGr" name="through 16_10+11_10"/>
        <phase duration="5"  state="rrrryyrrrrrrrrrryyyr"/>
        <phase duration="30" state="rrrrrrGGrrrrrrrrrrrG" name="left 16_10+11_10"/>
        <phase duration="5"  state="rrrrrryyrrrrrrrrrrry"/>
        <phase duration="30" state="GGrrrrrrrrrrGGGrrrrr" name="through 9_10+15_10"/>
        <phase duration="5"  state="yyrrrrrrrrrryyyrrrrr"/>
        <phase duration="30" state="rrGGrrrrrrrrrrrGrrrr" name="left 9_10+15_10"/>
        <phase duration="5"  state="rryyrrrrrrrrrrryrrrr"/>
        <phase duration="30" state="rrrrrrrrGGGGGrrrrrrr" name="approach 17_10"/>
        <phase duration="5"  state="rrrrrrrryyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="11" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGrrrrGGr" name="through 10_11+12_11"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 10_11+12_11"/>
        <phase duration="5"  state="GrryryGrryry"/>
        <phase duration="30" state="GGrrrrGGrrrr" name="through 4_11+14_11"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 4_11+14_11"/>
        <phase duration="5"  state="yryGrryryGrr"/>
    </tlLogic>
    <tlLogic id="12" type="static" programID="0" offset="0">
        <phase duration="30" state="GGgrrrGGG" name="main 3_12+13_12"/>
        <phase duration="5"  state="yyyrrrGyy"/>
        <phase duration="30" state="rrrGGGGrr" name="side 11_12"/>
        <phase duration="5"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="14" type="static" programID="0" offset="0">
        <phase duration="30" state="GGgrrrGGG" name="main 11_14+23_14"/>
        <phase duration="5"  state="yyyrrrGyy"/>
        <phase duration="30" state="rrrGGGGrr" name="side 15_14"/>
        <phase duration="5"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="15" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGrrrrGGr" name="through 19_15+14_15"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 19_15+14_15"/>
        <phase duration="5"  state="GrryryGrryry"/>
        <phase duration="30" state="GGrrrrGGrrrr" name="through 10_15+22_15"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 10_15+22_15"/>
        <phase duration="5"  state="yryGrryryGrr"/>
    </tlLogic>
    <tlLogic id="16" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGrrrrGGr" name="through 18_16+10_16"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 18_16+10_16"/>
        <phase duration="5"  state="GrryryGrryry"/>
        <phase duration="30" state="GGrrrrGGrrrr" name="through 8_16+17_16"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 8_16+17_16"/>
        <phase duration="5"  state="yryGrryryGrr"/>
    </tlLogic>
    <tlLogic id="17" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGGGgrrr" name="main 16_17+19_17"/>
        <phase duration="5"  state="Gyyyyyrrr"/>
        <phase duration="30" state="GrrrrrGGG" name="side 10_17"/>
        <phase duration="5"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="18" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGGGgrrr" name="main 7_18+20_18"/>
        <phase duration="5"  state="Gyyyyyrrr"/>
        <phase duration="30" state="GrrrrrGGG" name="side 16_18"/>
        <phase duration="5"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="19" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGGGgrrr" name="main 17_19+20_19"/>
        <phase duration="5"  state="Gyyyyyrrr"/>
        <phase duration="30" state="GrrrrrGGG" name="side 15_19"/>
        <phase duration="5"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="20" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGrrrrGGr" name="through 18_20+22_20"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 18_20+22_20"/>
        <phase duration="5"  state="GrryryGrryry"/>
        <phase duration="30" state="GGrrrrGGrrrr" name="through 19_20+21_20"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 19_20+21_20"/>
        <phase duration="5"  state="yryGrryryGrr"/>
    </tlLogic>
    <tlLogic id="21" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGGGGg" name="main 20_21+24_21"/>
        <phase duration="5"  state="rrrGyyyyy"/>
        <phase duration="30" state="GGGGrrrrr" name="side 22_21"/>
        <phase duration="5"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="22" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrrrrGGrrrr" name="through 15_22+21_22"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 15_22+21_22"/>
        <phase duration="5"  state="yryGrryryGrr"/>
        <phase duration="30" state="rrrGGrrrrGGr" name="through 23_22+20_22"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 23_22+20_22"/>
        <phase duration="5"  state="GrryryGrryry"/>
    </tlLogic>
    <tlLogic id="24" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGGGGg" name="main 21_24+13_24"/>
        <phase duration="5"  state="rrrGyyyyy"/>
        <phase duration="30" state="GGGGrrrrr" name="side 23_24"/>
        <phase duration="5"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="30" state="GGgrrrGGG" name="main 5_4+3_4"/>
        <phase duration="5"  state="yyyrrrGyy"/>
        <phase duration="30" state="rrrGGGGrr" name="side 11_4"/>
        <phase duration="5"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGGGgrrr" name="main 2_6+8_6"/>
        <phase duration="5"  state="Gyyyyyrrr"/>
        <phase duration="30" state="GrrrrrGGG" name="side 5_6"/>
        <phase duration="5"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrGGrrrrGGr" name="through 7_8+9_8"/>
        <phase duration="5"  state="rrrGyrrrrGyr"/>
        <phase duration="30" state="GrrGrGGrrGrG" name="left 7_8+9_8"/>
        <phase duration="5"  state="GrryryGrryry"/>
        <phase duration="30" state="GGrrrrGGrrrr" name="through 6_8+16_8"/>
        <phase duration="5"  state="GyrrrrGyrrrr"/>
        <phase duration="30" state="GrGGrrGrGGrr" name="left 6_8+16_8"/>
        <phase duration="5"  state="yryGrryryGrr"/>
    </tlLogic>
    <tlLogic id="9" type="static" programID="0" offset="0">
        <phase duration="30" state="GGgrrrGGG" name="main 5_9+10_9"/>
        <phase duration="5"  state="yyyrrrGyy"/>
        <phase duration="30" state="rrrGGGGrr" name="side 8_9"/>
        <phase duration="5"  state="rrryyyGrr"/>
    </tlLogic>

    <junction id="1" type="priority" x="100.00" y="1020.00" incLanes="2_1_0 2_1_1 3_1_0 3_1_1 e1_1_0 e1_1_1" intLanes=":1_0_0 :1_7_0 :1_2_0 :1_3_0 :1_4_0 :1_5_0 :1_5_1" shape="110.40,1026.40 110.40,1013.60 108.18,1013.16 107.40,1012.60 106.84,1011.82 106.51,1010.82 106.40,1009.60 93.60,1009.60 93.16,1011.82 92.60,1012.60 91.82,1013.16 90.82,1013.49 89.60,1013.60 89.60,1026.40">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1100000" foes="1101000" cont="1"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="10" type="traffic_light" x="440.00" y="640.00" incLanes="9_10_0 9_10_1 16_10_0 16_10_1 17_10_0 17_10_1 15_10_0 15_10_1 11_10_0 11_10_1" intLanes=":10_0_0 :10_1_0 :10_2_0 :10_3_0 :10_4_0 :10_5_0 :10_6_0 :10_7_0 :10_8_0 :10_9_0 :10_10_0 :10_11_0 :10_12_0 :10_13_0 :10_14_0 :10_15_0 :10_16_0 :10_17_0 :10_18_0 :10_19_0" shape="433.60,650.40 446.40,650.40 448.70,648.18 451.58,647.40 455.60,646.84 460.78,646.51 467.11,646.40 467.11,633.60 466.54,631.54 459.95,620.57 455.81,622.94 452.42,624.64 449.79,625.66 447.91,626.02 446.78,625.69 446.40,624.70 433.60,624.70 433.49,627.42 433.16,629.64 432.60,631.37 431.82,632.61 430.82,633.35 429.60,633.60 429.60,646.40 431.82,646.84 432.60,647.40 433.16,648.18 433.49,649.18">
        <request index="0"  response="00000000000000000000" foes="00000000010000100000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111000010000100000" cont="0"/>
        <request index="2"  response="00000110000000000000" foes="11000110110011100000" cont="0"/>
        <request index="3"  response="00000100000000000000" foes="10000100001011100000" cont="0"/>
        <request index="4"  response="00000100000000000000" foes="00000100001000000000" cont="0"/>
        <request index="5"  response="00000100000000001111" foes="10000100011000001111" cont="0"/>
        <request index="6"  response="01101100010000001100" foes="01101100111000001100" cont="0"/>
        <request index="7"  response="01000010010000001100" foes="01000010111000001100" cont="0"/>
        <request index="8"  response="01000010000000000000" foes="01000010000000000000" cont="0"/>
        <request index="9"  response="01000110000011111000" foes="01000110000011111000" cont="0"/>
        <request index="10" response="00000110000000100111" foes="11000110000011100111" cont="0"/>
        <request index="11" response="00101110000011000100" foes="00101110000011000100" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000000000000" cont="0"/>
        <request index="13" response="00000000000000000000" foes="01100000111110000100" cont="0"/>
        <request index="14" response="00000000000000000000" foes="01100000111001111100" cont="0"/>
        <request index="15" response="00000000000000000010" foes="11100000100001000010" cont="0"/>
        <request index="16" response="00000000000000000010" foes="00000000000000000010" cont="0"/>
        <request index="17" response="00001111000000000010" foes="00001111100001000010" cont="0"/>
        <request index="18" response="00001110010000000110" foes="00001110011111000110" cont="0"/>
        <request index="19" response="00001000010000101110" foes="00001000010000101110" cont="0"/>
    </junction>
    <junction id="11" type="traffic_light" x="260.00" y="640.00" incLanes="4_11_0 4_11_1 10_11_0 10_11_1 14_11_0 14_11_1 12_11_0 12_11_1" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_5_0 :11_6_0 :11_7_0 :11_8_0 :11_9_0 :11_10_0 :11_11_0" shape="253.60,650.40 266.40,650.40 266.84,648.18 267.40,647.40 268.18,646.84 269.18,646.51 270.40,646.40 270.40,633.60 268.18,633.16 267.40,632.60 266.84,631.82 266.51,630.82 266.40,629.60 253.60,629.60 253.16,631.82 252.60,632.60 251.82,633.16 250.82,633.49 249.60,633.60 249.60,646.40 251.82,646.84 252.60,647.40 253.16,648.18 253.49,649.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="100.00" y="640.00" incLanes="3_12_0 3_12_1 11_12_0 11_12_1 13_12_0 13_12_1" intLanes=":12_0_0 :12_0_1 :12_9_0 :12_3_0 :12_3_1 :12_5_0 :12_6_0 :12_7_0 :12_7_1" shape="93.60,650.40 106.40,650.40 106.84,648.18 107.40,647.40 108.18,646.84 109.18,646.51 110.40,646.40 110.40,633.60 108.18,633.16 107.40,632.60 106.84,631.82 106.51,630.82 106.40,629.60 93.60,629.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="13" type="priority" x="100.00" y="100.00" incLanes="12_13_0 12_13_1 24_13_0 24_13_1 e13_13_0 e13_13_1" intLanes=":13_0_0 :13_1_0 :13_2_0 :13_3_0 :13_3_1 :13_5_0 :13_7_0" shape="93.60,110.40 106.40,110.40 106.84,108.18 107.40,107.40 108.18,106.84 109.18,106.51 110.40,106.40 110.40,93.60 89.60,93.60 89.60,106.40 91.82,106.84 92.60,107.40 93.16,108.18 93.49,109.18">
        <request index="0" response="0011000" foes="0011000" cont="0"/>
        <request index="1" response="1011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="1000011" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0011000" foes="0011010" cont="1"/>
    </junction>
    <junction id="14" type="traffic_light" x="260.00" y="380.00" incLanes="11_14_0 11_14_1 15_14_0 15_14_1 23_14_0 23_14_1" intLanes=":14_0_0 :14_0_1 :14_9_0 :14_3_0 :14_3_1 :14_5_0 :14_6_0 :14_7_0 :14_7_1" shape="253.60,390.40 266.40,390.40 266.84,388.18 267.40,387.40 268.18,386.84 269.18,386.51 270.40,386.40 270.40,373.60 268.18,373.16 267.40,372.60 266.84,371.82 266.51,370.82 266.40,369.60 253.60,369.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="15" type="traffic_light" x="440.00" y="380.00" incLanes="10_15_0 10_15_1 19_15_0 19_15_1 22_15_0 22_15_1 14_15_0 14_15_1" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_3_0 :15_4_0 :15_5_0 :15_6_0 :15_7_0 :15_8_0 :15_9_0 :15_10_0 :15_11_0" shape="433.60,390.40 446.40,390.40 446.84,388.18 447.40,387.40 448.18,386.84 449.18,386.51 450.40,386.40 450.40,373.60 448.18,373.16 447.40,372.60 446.84,371.82 446.51,370.82 446.40,369.60 433.60,369.60 433.16,371.82 432.60,372.60 431.82,373.16 430.82,373.49 429.60,373.60 429.60,386.40 431.82,386.84 432.60,387.40 433.16,388.18 433.49,389.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="16" type="traffic_light" x="640.00" y="640.00" incLanes="8_16_0 8_16_1 18_16_0 18_16_1 17_16_0 17_16_1 10_16_0 10_16_1" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_5_0 :16_6_0 :16_7_0 :16_8_0 :16_9_0 :16_10_0 :16_11_0" shape="633.60,650.40 646.40,650.40 646.84,648.18 647.40,647.40 648.18,646.84 649.18,646.51 650.40,646.40 650.40,633.60 648.18,633.16 647.40,632.60 646.84,631.82 646.51,630.82 646.40,629.60 633.60,629.60 633.16,631.82 632.60,632.60 631.82,633.16 630.82,633.49 629.60,633.60 629.60,646.40 631.82,646.84 632.60,647.40 633.16,648.18 633.49,649.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="17" type="traffic_light" x="640.00" y="520.00" incLanes="16_17_0 16_17_1 19_17_0 19_17_1 10_17_0 10_17_1" intLanes=":17_0_0 :17_1_0 :17_1_1 :17_3_0 :17_3_1 :17_9_0 :17_6_0 :17_6_1 :17_8_0" shape="633.60,535.30 646.40,535.30 646.40,512.38 633.60,512.38 632.49,515.27 631.10,516.88 629.15,518.60 626.64,520.44 623.58,522.39 630.17,533.36 632.08,532.66 632.74,532.82 633.22,533.31 633.50,534.14">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="18" type="traffic_light" x="840.00" y="640.00" incLanes="7_18_0 7_18_1 20_18_0 20_18_1 16_18_0 16_18_1" intLanes=":18_0_0 :18_1_0 :18_1_1 :18_3_0 :18_3_1 :18_9_0 :18_6_0 :18_6_1 :18_8_0" shape="833.60,650.40 846.40,650.40 846.34,644.95 846.09,640.91 845.57,637.60 844.68,634.36 843.32,630.52 841.42,625.40 829.42,629.85 829.74,631.93 829.46,632.66 828.87,633.18 827.99,633.50 826.80,633.60 826.80,646.40 828.88,646.51 830.58,646.84 831.90,647.40 832.84,648.18 833.41,649.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="19" type="traffic_light" x="640.00" y="380.00" incLanes="17_19_0 17_19_1 20_19_0 20_19_1 15_19_0 15_19_1" intLanes=":19_0_0 :19_1_0 :19_1_1 :19_3_0 :19_3_1 :19_9_0 :19_6_0 :19_6_1 :19_8_0" shape="633.60,390.40 646.40,390.40 646.40,369.60 633.60,369.60 633.16,371.82 632.60,372.60 631.82,373.16 630.82,373.49 629.60,373.60 629.60,386.40 631.82,386.84 632.60,387.40 633.16,388.18 633.49,389.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="640.00" y="1020.00" incLanes="e2_2_0 e2_2_1 6_2_0 6_2_1 1_2_0 1_2_1" intLanes=":2_0_0 :2_7_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_5_1" shape="650.40,1026.40 650.40,1013.60 648.18,1013.16 647.40,1012.60 646.84,1011.82 646.51,1010.82 646.40,1009.60 633.60,1009.60 633.16,1011.82 632.60,1012.60 631.82,1013.16 630.82,1013.49 629.60,1013.60 629.60,1026.40">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1100000" foes="1101000" cont="1"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="20" type="traffic_light" x="640.00" y="100.00" incLanes="19_20_0 19_20_1 18_20_0 18_20_1 21_20_0 21_20_1 22_20_0 22_20_1" intLanes=":20_0_0 :20_1_0 :20_2_0 :20_3_0 :20_4_0 :20_5_0 :20_6_0 :20_7_0 :20_8_0 :20_9_0 :20_10_0 :20_11_0" shape="633.60,139.71 646.40,139.71 647.79,139.46 659.79,135.01 654.36,122.36 648.30,112.01 641.61,103.95 634.29,98.20 626.34,94.75 617.76,93.60 617.76,106.40 619.63,106.68 619.97,107.02 619.92,107.51 619.47,108.14 618.63,108.90 626.63,118.89 629.16,117.97 631.02,119.51 632.29,122.98 633.08,127.86 633.49,133.61">
        <request index="0"  response="000000010000" foes="000000010000" cont="0"/>
        <request index="1"  response="111100010000" foes="111100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000111" cont="0"/>
        <request index="5"  response="000000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000111000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000100000" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100010" cont="0"/>
        <request index="11" response="000100010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="21" type="traffic_light" x="440.00" y="100.00" incLanes="22_21_0 22_21_1 20_21_0 20_21_1 24_21_0 24_21_1" intLanes=":21_0_0 :21_0_1 :21_2_0 :21_3_0 :21_4_0 :21_4_1 :21_6_0 :21_6_1 :21_9_0" shape="433.60,110.40 446.40,110.40 446.84,108.18 447.40,107.40 448.18,106.84 449.18,106.51 450.40,106.40 450.40,93.60 429.60,93.60 429.60,106.40 431.82,106.84 432.60,107.40 433.16,108.18 433.49,109.18">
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
    <junction id="22" type="traffic_light" x="440.00" y="260.00" incLanes="15_22_0 15_22_1 20_22_0 20_22_1 21_22_0 21_22_1 23_22_0 23_22_1" intLanes=":22_0_0 :22_1_0 :22_2_0 :22_3_0 :22_4_0 :22_5_0 :22_6_0 :22_7_0 :22_8_0 :22_9_0 :22_10_0 :22_11_0" shape="433.60,270.40 446.40,270.40 446.71,267.92 447.64,265.34 449.18,262.68 451.34,259.94 454.12,257.10 457.52,254.18 449.52,244.19 447.79,245.13 447.18,245.06 446.75,244.63 446.49,243.84 446.40,242.68 433.60,242.68 433.49,246.02 433.16,248.75 432.60,250.87 431.82,252.39 430.82,253.30 429.60,253.60 429.60,266.40 431.82,266.84 432.60,267.40 433.16,268.18 433.49,269.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="23" type="priority" x="260.00" y="260.00" incLanes="14_23_0 14_23_1 22_23_0 22_23_1 24_23_0 24_23_1 e23_23_0 e23_23_1" intLanes=":23_0_0 :23_1_0 :23_12_0 :23_3_0 :23_4_0 :23_5_0 :23_6_0 :23_7_0 :23_13_0 :23_9_0 :23_10_0 :23_11_0" shape="253.60,270.40 266.40,270.40 266.84,268.18 267.40,267.40 268.18,266.84 269.18,266.51 270.40,266.40 270.40,253.60 268.18,253.16 267.40,252.60 266.84,251.82 266.51,250.82 266.40,249.60 253.60,249.60 253.16,251.82 252.60,252.60 251.82,253.16 250.82,253.49 249.60,253.60 249.60,266.40 251.82,266.84 252.60,267.40 253.16,268.18 253.49,269.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="1"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="24" type="traffic_light" x="260.00" y="100.00" incLanes="23_24_0 23_24_1 21_24_0 21_24_1 13_24_0 13_24_1" intLanes=":24_0_0 :24_0_1 :24_2_0 :24_3_0 :24_4_0 :24_4_1 :24_6_0 :24_6_1 :24_9_0" shape="253.60,110.40 266.40,110.40 266.84,108.18 267.40,107.40 268.18,106.84 269.18,106.51 270.40,106.40 270.40,93.60 249.60,93.60 249.60,106.40 251.82,106.84 252.60,107.40 253.16,108.18 253.49,109.18">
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
    <junction id="3" type="priority" x="100.00" y="880.00" incLanes="1_3_0 1_3_1 4_3_0 4_3_1 12_3_0 12_3_1 e3_3_0 e3_3_1" intLanes=":3_0_0 :3_1_0 :3_12_0 :3_3_0 :3_4_0 :3_5_0 :3_6_0 :3_7_0 :3_13_0 :3_9_0 :3_10_0 :3_11_0" shape="93.60,890.40 106.40,890.40 106.84,888.18 107.40,887.40 108.18,886.84 109.18,886.51 110.40,886.40 110.40,873.60 108.18,873.16 107.40,872.60 106.84,871.82 106.51,870.82 106.40,869.60 93.60,869.60 93.16,871.82 92.60,872.60 91.82,873.16 90.82,873.49 89.60,873.60 89.60,886.40 91.82,886.84 92.60,887.40 93.16,888.18 93.49,889.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="1"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="260.00" y="880.00" incLanes="5_4_0 5_4_1 11_4_0 11_4_1 3_4_0 3_4_1" intLanes=":4_0_0 :4_0_1 :4_9_0 :4_3_0 :4_3_1 :4_5_0 :4_6_0 :4_7_0 :4_7_1" shape="270.40,886.40 270.40,873.60 268.18,873.16 267.40,872.60 266.84,871.82 266.51,870.82 266.40,869.60 253.60,869.60 253.16,871.82 252.60,872.60 251.82,873.16 250.82,873.49 249.60,873.60 249.60,886.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="5" type="priority" x="440.00" y="880.00" incLanes="e5_5_0 e5_5_1 6_5_0 6_5_1 9_5_0 9_5_1 4_5_0 4_5_1" intLanes=":5_0_0 :5_1_0 :5_12_0 :5_3_0 :5_4_0 :5_5_0 :5_6_0 :5_7_0 :5_13_0 :5_9_0 :5_10_0 :5_11_0" shape="433.60,890.40 446.40,890.40 446.84,888.18 447.40,887.40 448.18,886.84 449.18,886.51 450.40,886.40 450.40,873.60 448.18,873.16 447.40,872.60 446.84,871.82 446.51,870.82 446.40,869.60 433.60,869.60 433.16,871.82 432.60,872.60 431.82,873.16 430.82,873.49 429.60,873.60 429.60,886.40 431.82,886.84 432.60,887.40 433.16,888.18 433.49,889.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="1"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="640.00" y="880.00" incLanes="2_6_0 2_6_1 8_6_0 8_6_1 5_6_0 5_6_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_9_0 :6_6_0 :6_6_1 :6_8_0" shape="633.60,890.40 646.40,890.40 646.40,869.60 633.60,869.60 633.16,871.82 632.60,872.60 631.82,873.16 630.82,873.49 629.60,873.60 629.60,886.40 631.82,886.84 632.60,887.40 633.16,888.18 633.49,889.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="7" type="priority" x="840.00" y="760.00" incLanes="e7_7_0 e7_7_1 18_7_0 18_7_1 8_7_0 8_7_1" intLanes=":7_0_0 :7_1_0 :7_1_1 :7_3_0 :7_7_0 :7_5_0 :7_6_0" shape="833.60,770.40 846.40,770.40 846.40,749.60 833.60,749.60 833.16,751.82 832.60,752.60 831.82,753.16 830.82,753.49 829.60,753.60 829.60,766.40 831.82,766.84 832.60,767.40 833.16,768.18 833.49,769.18">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="0000000" foes="1110000" cont="0"/>
        <request index="2" response="0000000" foes="1110000" cont="0"/>
        <request index="3" response="0000000" foes="0000000" cont="0"/>
        <request index="4" response="0000110" foes="1000110" cont="1"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0010110" foes="0010110" cont="0"/>
    </junction>
    <junction id="8" type="traffic_light" x="640.00" y="760.00" incLanes="6_8_0 6_8_1 7_8_0 7_8_1 16_8_0 16_8_1 9_8_0 9_8_1" intLanes=":8_0_0 :8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_5_0 :8_6_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0 :8_11_0" shape="633.60,770.40 646.40,770.40 646.84,768.18 647.40,767.40 648.18,766.84 649.18,766.51 650.40,766.40 650.40,753.60 648.18,753.16 647.40,752.60 646.84,751.82 646.51,750.82 646.40,749.60 633.60,749.60 633.16,751.82 632.60,752.60 631.82,753.16 630.82,753.49 629.60,753.60 629.60,766.40 631.82,766.84 632.60,767.40 633.16,768.18 633.49,769.18">
        <request index="0"  response="000000000000" foes="000000010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="2"  response="000010000000" foes="100010110000" cont="0"/>
        <request index="3"  response="000010000000" foes="000010000000" cont="0"/>
        <request index="4"  response="000010000111" foes="100010000111" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="010000111100" cont="0"/>
        <request index="8"  response="000000000010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000010" foes="000000000010" cont="0"/>
        <request index="10" response="000111000010" foes="000111100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="0"/>
    </junction>
    <junction id="9" type="traffic_light" x="440.00" y="760.00" incLanes="5_9_0 5_9_1 8_9_0 8_9_1 10_9_0 10_9_1" intLanes=":9_0_0 :9_0_1 :9_9_0 :9_3_0 :9_3_1 :9_5_0 :9_6_0 :9_7_0 :9_7_1" shape="433.60,770.40 446.40,770.40 446.84,768.18 447.40,767.40 448.18,766.84 449.18,766.51 450.40,766.40 450.40,753.60 448.18,753.16 447.40,752.60 446.84,751.82 446.51,750.82 446.40,749.60 433.60,749.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="e1" type="dead_end" x="-900.00" y="1020.00" incLanes="1_e1_0 1_e1_1" intLanes="" shape="-900.00,1020.00 -900.00,1026.40 -900.00,1020.00"/>
    <junction id="e13" type="dead_end" x="-900.00" y="100.00" incLanes="13_e13_0 13_e13_1" intLanes="" shape="-900.00,100.00 -900.00,106.40 -900.00,100.00"/>
    <junction id="e2" type="dead_end" x="1640.00" y="1020.00" incLanes="2_e2_0 2_e2_1" intLanes="" shape="1640.00,1020.00 1640.00,1013.60 1640.00,1020.00"/>
    <junction id="e23" type="dead_end" x="-740.00" y="260.00" incLanes="23_e23_0 23_e23_1" intLanes="" shape="-740.00,260.00 -740.00,266.40 -740.00,260.00"/>
    <junction id="e3" type="dead_end" x="-900.00" y="880.00" incLanes="3_e3_0 3_e3_1" intLanes="" shape="-900.00,880.00 -900.00,886.40 -900.00,880.00"/>
    <junction id="e5" type="dead_end" x="440.00" y="1880.00" incLanes="5_e5_0 5_e5_1" intLanes="" shape="440.00,1880.00 446.40,1880.00 440.00,1880.00"/>
    <junction id="e7" type="dead_end" x="840.00" y="1760.00" incLanes="7_e7_0 7_e7_1" intLanes="" shape="840.00,1760.00 846.40,1760.00 840.00,1760.00"/>

    <junction id=":1_7_0" type="internal" x="105.44" y="1020.89" incLanes=":1_1_0 e1_1_0 e1_1_1" intLanes=":1_3_0 :1_5_0 :1_5_1"/>
    <junction id=":12_9_0" type="internal" x="99.11" y="645.44" incLanes=":12_2_0 13_12_0 13_12_1" intLanes=":12_5_0 :12_7_0 :12_7_1"/>
    <junction id=":13_7_0" type="internal" x="94.56" y="99.11" incLanes=":13_6_0 24_13_0 24_13_1" intLanes=":13_1_0 :13_3_0 :13_3_1"/>
    <junction id=":14_9_0" type="internal" x="259.11" y="385.44" incLanes=":14_2_0 23_14_0 23_14_1" intLanes=":14_5_0 :14_7_0 :14_7_1"/>
    <junction id=":17_9_0" type="internal" x="640.88" y="515.89" incLanes=":17_5_0 16_17_0 16_17_1" intLanes=":17_1_0 :17_1_1 :17_8_0"/>
    <junction id=":18_9_0" type="internal" x="838.07" y="632.38" incLanes=":18_5_0 7_18_0 7_18_1" intLanes=":18_1_0 :18_1_1 :18_8_0"/>
    <junction id=":19_9_0" type="internal" x="640.89" y="374.56" incLanes=":19_5_0 17_19_0 17_19_1" intLanes=":19_1_0 :19_1_1 :19_8_0"/>
    <junction id=":2_7_0" type="internal" x="645.44" y="1020.89" incLanes=":2_1_0 1_2_0 1_2_1" intLanes=":2_3_0 :2_5_0 :2_5_1"/>
    <junction id=":21_9_0" type="internal" x="434.56" y="99.11" incLanes=":21_8_0 20_21_0 20_21_1" intLanes=":21_2_0 :21_4_0 :21_4_1"/>
    <junction id=":23_12_0" type="internal" x="262.04" y="261.02" incLanes=":23_2_0 24_23_0" intLanes=":23_4_0 :23_5_0 :23_6_0 :23_7_0 :23_10_0 :23_11_0"/>
    <junction id=":23_13_0" type="internal" x="257.96" y="258.98" incLanes=":23_8_0 14_23_0" intLanes=":23_0_0 :23_1_0 :23_4_0 :23_5_0 :23_10_0 :23_11_0"/>
    <junction id=":24_9_0" type="internal" x="254.56" y="99.11" incLanes=":24_8_0 21_24_0 21_24_1" intLanes=":24_2_0 :24_4_0 :24_4_1"/>
    <junction id=":3_12_0" type="internal" x="102.04" y="881.02" incLanes=":3_2_0 12_3_0" intLanes=":3_4_0 :3_5_0 :3_6_0 :3_7_0 :3_10_0 :3_11_0"/>
    <junction id=":3_13_0" type="internal" x="97.96" y="878.98" incLanes=":3_8_0 1_3_0" intLanes=":3_0_0 :3_1_0 :3_4_0 :3_5_0 :3_10_0 :3_11_0"/>
    <junction id=":4_9_0" type="internal" x="265.44" y="880.89" incLanes=":4_2_0 3_4_0 3_4_1" intLanes=":4_5_0 :4_7_0 :4_7_1"/>
    <junction id=":5_12_0" type="internal" x="442.04" y="881.02" incLanes=":5_2_0 9_5_0" intLanes=":5_4_0 :5_5_0 :5_6_0 :5_7_0 :5_10_0 :5_11_0"/>
    <junction id=":5_13_0" type="internal" x="437.96" y="878.98" incLanes=":5_8_0 e5_5_0" intLanes=":5_0_0 :5_1_0 :5_4_0 :5_5_0 :5_10_0 :5_11_0"/>
    <junction id=":6_9_0" type="internal" x="640.89" y="874.56" incLanes=":6_5_0 2_6_0 2_6_1" intLanes=":6_1_0 :6_1_1 :6_8_0"/>
    <junction id=":7_7_0" type="internal" x="840.89" y="754.56" incLanes=":7_4_0 e7_7_0 e7_7_1" intLanes=":7_1_0 :7_1_1 :7_6_0"/>
    <junction id=":9_9_0" type="internal" x="439.11" y="765.44" incLanes=":9_2_0 10_9_0 10_9_1" intLanes=":9_5_0 :9_7_0 :9_7_1"/>

    <connection from="10_11" to="11_4" fromLane="0" toLane="0" via=":11_3_0" tl="11" linkIndex="3" dir="r" state="o"/>
    <connection from="10_11" to="11_12" fromLane="0" toLane="0" via=":11_4_0" tl="11" linkIndex="4" dir="s" state="o"/>
    <connection from="10_11" to="11_14" fromLane="1" toLane="1" via=":11_5_0" tl="11" linkIndex="5" dir="l" state="o"/>
    <connection from="10_15" to="15_14" fromLane="0" toLane="0" via=":15_0_0" tl="15" linkIndex="0" dir="r" state="O"/>
    <connection from="10_15" to="15_22" fromLane="0" toLane="0" via=":15_1_0" tl="15" linkIndex="1" dir="s" state="O"/>
    <connection from="10_15" to="15_19" fromLane="1" toLane="1" via=":15_2_0" tl="15" linkIndex="2" dir="l" state="o"/>
    <connection from="10_16" to="16_17" fromLane="0" toLane="0" via=":16_9_0" tl="16" linkIndex="9" dir="r" state="o"/>
    <connection from="10_16" to="16_18" fromLane="0" toLane="0" via=":16_10_0" tl="16" linkIndex="10" dir="s" state="o"/>
    <connection from="10_16" to="16_8" fromLane="1" toLane="1" via=":16_11_0" tl="16" linkIndex="11" dir="l" state="o"/>
    <connection from="10_17" to="17_19" fromLane="0" toLane="0" via=":17_6_0" tl="17" linkIndex="6" dir="r" state="o"/>
    <connection from="10_17" to="17_19" fromLane="1" toLane="1" via=":17_6_1" tl="17" linkIndex="7" dir="r" state="o"/>
    <connection from="10_17" to="17_16" fromLane="1" toLane="1" via=":17_8_0" tl="17" linkIndex="8" dir="l" state="o"/>
    <connection from="10_9" to="9_8" fromLane="0" toLane="0" via=":9_6_0" tl="9" linkIndex="6" dir="r" state="O"/>
    <connection from="10_9" to="9_5" fromLane="0" toLane="0" via=":9_7_0" tl="9" linkIndex="7" dir="s" state="O"/>
    <connection from="10_9" to="9_5" fromLane="1" toLane="1" via=":9_7_1" tl="9" linkIndex="8" dir="s" state="O"/>
    <connection from="11_10" to="10_15" fromLane="0" toLane="0" via=":10_16_0" tl="10" linkIndex="16" dir="r" state="o"/>
    <connection from="11_10" to="10_17" fromLane="0" toLane="0" via=":10_17_0" tl="10" linkIndex="17" dir="R" state="o"/>
    <connection from="11_10" to="10_16" fromLane="0" toLane="0" via=":10_18_0" tl="10" linkIndex="18" dir="s" state="o"/>
    <connection from="11_10" to="10_9" fromLane="1" toLane="1" via=":10_19_0" tl="10" linkIndex="19" dir="l" state="o"/>
    <connection from="11_12" to="12_3" fromLane="0" toLane="0" via=":12_3_0" tl="12" linkIndex="3" dir="r" state="o"/>
    <connection from="11_12" to="12_3" fromLane="1" toLane="1" via=":12_3_1" tl="12" linkIndex="4" dir="r" state="o"/>
    <connection from="11_12" to="12_13" fromLane="1" toLane="1" via=":12_5_0" tl="12" linkIndex="5" dir="l" state="o"/>
    <connection from="11_14" to="14_23" fromLane="0" toLane="0" via=":14_0_0" tl="14" linkIndex="0" dir="s" state="O"/>
    <connection from="11_14" to="14_23" fromLane="1" toLane="1" via=":14_0_1" tl="14" linkIndex="1" dir="s" state="O"/>
    <connection from="11_14" to="14_15" fromLane="1" toLane="1" via=":14_2_0" tl="14" linkIndex="2" dir="l" state="o"/>
    <connection from="11_4" to="4_5" fromLane="0" toLane="0" via=":4_3_0" tl="4" linkIndex="3" dir="r" state="o"/>
    <connection from="11_4" to="4_5" fromLane="1" toLane="1" via=":4_3_1" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="11_4" to="4_3" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="l" state="o"/>
    <connection from="12_11" to="11_14" fromLane="0" toLane="0" via=":11_9_0" tl="11" linkIndex="9" dir="r" state="o"/>
    <connection from="12_11" to="11_10" fromLane="0" toLane="0" via=":11_10_0" tl="11" linkIndex="10" dir="s" state="o"/>
    <connection from="12_11" to="11_4" fromLane="1" toLane="1" via=":11_11_0" tl="11" linkIndex="11" dir="l" state="o"/>
    <connection from="12_13" to="13_e13" fromLane="0" toLane="0" via=":13_0_0" dir="r" state="m"/>
    <connection from="12_13" to="13_24" fromLane="1" toLane="1" via=":13_1_0" dir="l" state="m"/>
    <connection from="12_3" to="3_4" fromLane="0" toLane="0" via=":3_6_0" dir="r" state="M"/>
    <connection from="12_3" to="3_1" fromLane="0" toLane="0" via=":3_7_0" dir="s" state="M"/>
    <connection from="12_3" to="3_e3" fromLane="1" toLane="1" via=":3_8_0" dir="l" state="m"/>
    <connection from="13_12" to="12_11" fromLane="0" toLane="0" via=":12_6_0" tl="12" linkIndex="6" dir="r" state="O"/>
    <connection from="13_12" to="12_3" fromLane="0" toLane="0" via=":12_7_0" tl="12" linkIndex="7" dir="s" state="O"/>
    <connection from="13_12" to="12_3" fromLane="1" toLane="1" via=":12_7_1" tl="12" linkIndex="8" dir="s" state="O"/>
    <connection from="13_24" to="24_21" fromLane="0" toLane="0" via=":24_6_0" tl="24" linkIndex="6" dir="s" state="O"/>
    <connection from="13_24" to="24_21" fromLane="1" toLane="1" via=":24_6_1" tl="24" linkIndex="7" dir="s" state="O"/>
    <connection from="13_24" to="24_23" fromLane="1" toLane="1" via=":24_8_0" tl="24" linkIndex="8" dir="l" state="o"/>
    <connection from="14_11" to="11_10" fromLane="0" toLane="0" via=":11_6_0" tl="11" linkIndex="6" dir="r" state="O"/>
    <connection from="14_11" to="11_4" fromLane="0" toLane="0" via=":11_7_0" tl="11" linkIndex="7" dir="s" state="O"/>
    <connection from="14_11" to="11_12" fromLane="1" toLane="1" via=":11_8_0" tl="11" linkIndex="8" dir="l" state="o"/>
    <connection from="14_15" to="15_22" fromLane="0" toLane="0" via=":15_9_0" tl="15" linkIndex="9" dir="r" state="o"/>
    <connection from="14_15" to="15_19" fromLane="0" toLane="0" via=":15_10_0" tl="15" linkIndex="10" dir="s" state="o"/>
    <connection from="14_15" to="15_10" fromLane="1" toLane="1" via=":15_11_0" tl="15" linkIndex="11" dir="l" state="o"/>
    <connection from="14_23" to="23_e23" fromLane="0" toLane="0" via=":23_0_0" dir="r" state="M"/>
    <connection from="14_23" to="23_24" fromLane="0" toLane="0" via=":23_1_0" dir="s" state="M"/>
    <connection from="14_23" to="23_22" fromLane="1" toLane="1" via=":23_2_0" dir="l" state="m"/>
    <connection from="15_10" to="10_17" fromLane="0" toLane="0" via=":10_12_0" tl="10" linkIndex="12" dir="r" state="O"/>
    <connection from="15_10" to="10_16" fromLane="0" toLane="0" via=":10_13_0" tl="10" linkIndex="13" dir="R" state="O"/>
    <connection from="15_10" to="10_9" fromLane="0" toLane="0" via=":10_14_0" tl="10" linkIndex="14" dir="s" state="O"/>
    <connection from="15_10" to="10_11" fromLane="1" toLane="1" via=":10_15_0" tl="10" linkIndex="15" dir="l" state="o"/>
    <connection from="15_14" to="14_11" fromLane="0" toLane="0" via=":14_3_0" tl="14" linkIndex="3" dir="r" state="o"/>
    <connection from="15_14" to="14_11" fromLane="1" toLane="1" via=":14_3_1" tl="14" linkIndex="4" dir="r" state="o"/>
    <connection from="15_14" to="14_23" fromLane="1" toLane="1" via=":14_5_0" tl="14" linkIndex="5" dir="l" state="o"/>
    <connection from="15_19" to="19_20" fromLane="0" toLane="0" via=":19_6_0" tl="19" linkIndex="6" dir="r" state="o"/>
    <connection from="15_19" to="19_20" fromLane="1" toLane="1" via=":19_6_1" tl="19" linkIndex="7" dir="r" state="o"/>
    <connection from="15_19" to="19_17" fromLane="1" toLane="1" via=":19_8_0" tl="19" linkIndex="8" dir="l" state="o"/>
    <connection from="15_22" to="22_23" fromLane="0" toLane="0" via=":22_0_0" tl="22" linkIndex="0" dir="r" state="O"/>
    <connection from="15_22" to="22_21" fromLane="0" toLane="0" via=":22_1_0" tl="22" linkIndex="1" dir="s" state="O"/>
    <connection from="15_22" to="22_20" fromLane="1" toLane="1" via=":22_2_0" tl="22" linkIndex="2" dir="l" state="o"/>
    <connection from="16_10" to="10_9" fromLane="0" toLane="0" via=":10_4_0" tl="10" linkIndex="4" dir="r" state="o"/>
    <connection from="16_10" to="10_11" fromLane="0" toLane="0" via=":10_5_0" tl="10" linkIndex="5" dir="s" state="o"/>
    <connection from="16_10" to="10_15" fromLane="1" toLane="1" via=":10_6_0" tl="10" linkIndex="6" dir="L" state="o"/>
    <connection from="16_10" to="10_17" fromLane="1" toLane="1" via=":10_7_0" tl="10" linkIndex="7" dir="l" state="o"/>
    <connection from="16_17" to="17_10" fromLane="0" toLane="0" via=":17_0_0" tl="17" linkIndex="0" dir="r" state="O"/>
    <connection from="16_17" to="17_19" fromLane="0" toLane="0" via=":17_1_0" tl="17" linkIndex="1" dir="s" state="O"/>
    <connection from="16_17" to="17_19" fromLane="1" toLane="1" via=":17_1_1" tl="17" linkIndex="2" dir="s" state="O"/>
    <connection from="16_18" to="18_20" fromLane="0" toLane="0" via=":18_6_0" tl="18" linkIndex="6" dir="r" state="o"/>
    <connection from="16_18" to="18_20" fromLane="1" toLane="1" via=":18_6_1" tl="18" linkIndex="7" dir="r" state="o"/>
    <connection from="16_18" to="18_7" fromLane="1" toLane="1" via=":18_8_0" tl="18" linkIndex="8" dir="l" state="o"/>
    <connection from="16_8" to="8_7" fromLane="0" toLane="0" via=":8_6_0" tl="8" linkIndex="6" dir="r" state="O"/>
    <connection from="16_8" to="8_6" fromLane="0" toLane="0" via=":8_7_0" tl="8" linkIndex="7" dir="s" state="O"/>
    <connection from="16_8" to="8_9" fromLane="1" toLane="1" via=":8_8_0" tl="8" linkIndex="8" dir="l" state="o"/>
    <connection from="17_10" to="10_16" fromLane="0" toLane="0" via=":10_8_0" tl="10" linkIndex="8" dir="r" state="o"/>
    <connection from="17_10" to="10_9" fromLane="0" toLane="0" via=":10_9_0" tl="10" linkIndex="9" dir="R" state="o"/>
    <connection from="17_10" to="10_11" fromLane="0" toLane="0" via=":10_10_0" tl="10" linkIndex="10" dir="s" state="o"/>
    <connection from="17_10" to="10_15" fromLane="1" toLane="1" via=":10_11_0" tl="10" linkIndex="11" dir="l" state="o"/>
    <connection from="17_16" to="16_18" fromLane="0" toLane="0" via=":16_6_0" tl="16" linkIndex="6" dir="r" state="O"/>
    <connection from="17_16" to="16_8" fromLane="0" toLane="0" via=":16_7_0" tl="16" linkIndex="7" dir="s" state="O"/>
    <connection from="17_16" to="16_10" fromLane="1" toLane="1" via=":16_8_0" tl="16" linkIndex="8" dir="l" state="o"/>
    <connection from="17_19" to="19_15" fromLane="0" toLane="0" via=":19_0_0" tl="19" linkIndex="0" dir="r" state="O"/>
    <connection from="17_19" to="19_20" fromLane="0" toLane="0" via=":19_1_0" tl="19" linkIndex="1" dir="s" state="O"/>
    <connection from="17_19" to="19_20" fromLane="1" toLane="1" via=":19_1_1" tl="19" linkIndex="2" dir="s" state="O"/>
    <connection from="18_16" to="16_8" fromLane="0" toLane="0" via=":16_3_0" tl="16" linkIndex="3" dir="r" state="o"/>
    <connection from="18_16" to="16_10" fromLane="0" toLane="0" via=":16_4_0" tl="16" linkIndex="4" dir="s" state="o"/>
    <connection from="18_16" to="16_17" fromLane="1" toLane="1" via=":16_5_0" tl="16" linkIndex="5" dir="l" state="o"/>
    <connection from="18_20" to="20_19" fromLane="0" toLane="0" via=":20_3_0" tl="20" linkIndex="3" dir="r" state="O"/>
    <connection from="18_20" to="20_22" fromLane="0" toLane="0" via=":20_4_0" tl="20" linkIndex="4" dir="r" state="O"/>
    <connection from="18_20" to="20_21" fromLane="1" toLane="1" via=":20_5_0" tl="20" linkIndex="5" dir="R" state="O"/>
    <connection from="18_7" to="7_e7" fromLane="0" toLane="0" via=":7_3_0" dir="s" state="M"/>
    <connection from="18_7" to="7_8" fromLane="1" toLane="1" via=":7_4_0" dir="l" state="m"/>
    <connection from="19_15" to="15_10" fromLane="0" toLane="0" via=":15_3_0" tl="15" linkIndex="3" dir="r" state="o"/>
    <connection from="19_15" to="15_14" fromLane="0" toLane="0" via=":15_4_0" tl="15" linkIndex="4" dir="s" state="o"/>
    <connection from="19_15" to="15_22" fromLane="1" toLane="1" via=":15_5_0" tl="15" linkIndex="5" dir="l" state="o"/>
    <connection from="19_17" to="17_16" fromLane="0" toLane="0" via=":17_3_0" tl="17" linkIndex="3" dir="s" state="O"/>
    <connection from="19_17" to="17_16" fromLane="1" toLane="1" via=":17_3_1" tl="17" linkIndex="4" dir="s" state="O"/>
    <connection from="19_17" to="17_10" fromLane="1" toLane="1" via=":17_5_0" tl="17" linkIndex="5" dir="l" state="o"/>
    <connection from="19_20" to="20_22" fromLane="0" toLane="0" via=":20_0_0" tl="20" linkIndex="0" dir="r" state="o"/>
    <connection from="19_20" to="20_21" fromLane="0" toLane="0" via=":20_1_0" tl="20" linkIndex="1" dir="R" state="o"/>
    <connection from="19_20" to="20_18" fromLane="1" toLane="1" via=":20_2_0" tl="20" linkIndex="2" dir="l" state="o"/>
    <connection from="1_2" to="2_6" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="M"/>
    <connection from="1_2" to="2_e2" fromLane="0" toLane="0" via=":2_5_0" dir="s" state="M"/>
    <connection from="1_2" to="2_e2" fromLane="1" toLane="1" via=":2_5_1" dir="s" state="M"/>
    <connection from="1_3" to="3_e3" fromLane="0" toLane="0" via=":3_0_0" dir="r" state="M"/>
    <connection from="1_3" to="3_12" fromLane="0" toLane="0" via=":3_1_0" dir="s" state="M"/>
    <connection from="1_3" to="3_4" fromLane="1" toLane="1" via=":3_2_0" dir="l" state="m"/>
    <connection from="20_18" to="18_7" fromLane="0" toLane="0" via=":18_3_0" tl="18" linkIndex="3" dir="s" state="O"/>
    <connection from="20_18" to="18_7" fromLane="1" toLane="1" via=":18_3_1" tl="18" linkIndex="4" dir="s" state="O"/>
    <connection from="20_18" to="18_16" fromLane="1" toLane="1" via=":18_5_0" tl="18" linkIndex="5" dir="l" state="o"/>
    <connection from="20_19" to="19_17" fromLane="0" toLane="0" via=":19_3_0" tl="19" linkIndex="3" dir="s" state="O"/>
    <connection from="20_19" to="19_17" fromLane="1" toLane="1" via=":19_3_1" tl="19" linkIndex="4" dir="s" state="O"/>
    <connection from="20_19" to="19_15" fromLane="1" toLane="1" via=":19_5_0" tl="19" linkIndex="5" dir="l" state="o"/>
    <connection from="20_21" to="21_22" fromLane="0" toLane="0" via=":21_3_0" tl="21" linkIndex="3" dir="r" state="O"/>
    <connection from="20_21" to="21_24" fromLane="0" toLane="0" via=":21_4_0" tl="21" linkIndex="4" dir="s" state="O"/>
    <connection from="20_21" to="21_24" fromLane="1" toLane="1" via=":21_4_1" tl="21" linkIndex="5" dir="s" state="O"/>
    <connection from="20_22" to="22_15" fromLane="0" toLane="0" via=":22_3_0" tl="22" linkIndex="3" dir="r" state="o"/>
    <connection from="20_22" to="22_23" fromLane="0" toLane="0" via=":22_4_0" tl="22" linkIndex="4" dir="s" state="o"/>
    <connection from="20_22" to="22_21" fromLane="1" toLane="1" via=":22_5_0" tl="22" linkIndex="5" dir="l" state="o"/>
    <connection from="21_20" to="20_18" fromLane="0" toLane="0" via=":20_6_0" tl="20" linkIndex="6" dir="L" state="O"/>
    <connection from="21_20" to="20_19" fromLane="0" toLane="0" via=":20_7_0" tl="20" linkIndex="7" dir="L" state="o"/>
    <connection from="21_20" to="20_22" fromLane="1" toLane="1" via=":20_8_0" tl="20" linkIndex="8" dir="l" state="o"/>
    <connection from="21_22" to="22_20" fromLane="0" toLane="0" via=":22_6_0" tl="22" linkIndex="6" dir="r" state="O"/>
    <connection from="21_22" to="22_15" fromLane="0" toLane="0" via=":22_7_0" tl="22" linkIndex="7" dir="s" state="O"/>
    <connection from="21_22" to="22_23" fromLane="1" toLane="1" via=":22_8_0" tl="22" linkIndex="8" dir="l" state="o"/>
    <connection from="21_24" to="24_23" fromLane="0" toLane="0" via=":24_3_0" tl="24" linkIndex="3" dir="r" state="O"/>
    <connection from="21_24" to="24_13" fromLane="0" toLane="0" via=":24_4_0" tl="24" linkIndex="4" dir="s" state="O"/>
    <connection from="21_24" to="24_13" fromLane="1" toLane="1" via=":24_4_1" tl="24" linkIndex="5" dir="s" state="O"/>
    <connection from="22_15" to="15_19" fromLane="0" toLane="0" via=":15_6_0" tl="15" linkIndex="6" dir="r" state="O"/>
    <connection from="22_15" to="15_10" fromLane="0" toLane="0" via=":15_7_0" tl="15" linkIndex="7" dir="s" state="O"/>
    <connection from="22_15" to="15_14" fromLane="1" toLane="1" via=":15_8_0" tl="15" linkIndex="8" dir="l" state="o"/>
    <connection from="22_20" to="20_21" fromLane="0" toLane="0" via=":20_9_0" tl="20" linkIndex="9" dir="r" state="O"/>
    <connection from="22_20" to="20_18" fromLane="0" toLane="0" via=":20_10_0" tl="20" linkIndex="10" dir="l" state="o"/>
    <connection from="22_20" to="20_19" fromLane="1" toLane="1" via=":20_11_0" tl="20" linkIndex="11" dir="l" state="o"/>
    <connection from="22_21" to="21_24" fromLane="0" toLane="0" via=":21_0_0" tl="21" linkIndex="0" dir="r" state="o"/>
    <connection from="22_21" to="21_24" fromLane="1" toLane="1" via=":21_0_1" tl="21" linkIndex="1" dir="r" state="o"/>
    <connection from="22_21" to="21_20" fromLane="1" toLane="1" via=":21_2_0" tl="21" linkIndex="2" dir="l" state="o"/>
    <connection from="22_23" to="23_14" fromLane="0" toLane="0" via=":23_3_0" dir="r" state="m"/>
    <connection from="22_23" to="23_e23" fromLane="0" toLane="0" via=":23_4_0" dir="s" state="m"/>
    <connection from="22_23" to="23_24" fromLane="1" toLane="1" via=":23_5_0" dir="l" state="m"/>
    <connection from="23_14" to="14_15" fromLane="0" toLane="0" via=":14_6_0" tl="14" linkIndex="6" dir="r" state="O"/>
    <connection from="23_14" to="14_11" fromLane="0" toLane="0" via=":14_7_0" tl="14" linkIndex="7" dir="s" state="O"/>
    <connection from="23_14" to="14_11" fromLane="1" toLane="1" via=":14_7_1" tl="14" linkIndex="8" dir="s" state="O"/>
    <connection from="23_22" to="22_21" fromLane="0" toLane="0" via=":22_9_0" tl="22" linkIndex="9" dir="r" state="o"/>
    <connection from="23_22" to="22_20" fromLane="0" toLane="0" via=":22_10_0" tl="22" linkIndex="10" dir="s" state="o"/>
    <connection from="23_22" to="22_15" fromLane="1" toLane="1" via=":22_11_0" tl="22" linkIndex="11" dir="l" state="o"/>
    <connection from="23_24" to="24_13" fromLane="0" toLane="0" via=":24_0_0" tl="24" linkIndex="0" dir="r" state="o"/>
    <connection from="23_24" to="24_13" fromLane="1" toLane="1" via=":24_0_1" tl="24" linkIndex="1" dir="r" state="o"/>
    <connection from="23_24" to="24_21" fromLane="1" toLane="1" via=":24_2_0" tl="24" linkIndex="2" dir="l" state="o"/>
    <connection from="24_13" to="13_12" fromLane="0" toLane="0" via=":13_2_0" dir="r" state="M"/>
    <connection from="24_13" to="13_e13" fromLane="0" toLane="0" via=":13_3_0" dir="s" state="M"/>
    <connection from="24_13" to="13_e13" fromLane="1" toLane="1" via=":13_3_1" dir="s" state="M"/>
    <connection from="24_21" to="21_20" fromLane="0" toLane="0" via=":21_6_0" tl="21" linkIndex="6" dir="s" state="O"/>
    <connection from="24_21" to="21_20" fromLane="1" toLane="1" via=":21_6_1" tl="21" linkIndex="7" dir="s" state="O"/>
    <connection from="24_21" to="21_22" fromLane="1" toLane="1" via=":21_8_0" tl="21" linkIndex="8" dir="l" state="o"/>
    <connection from="24_23" to="23_22" fromLane="0" toLane="0" via=":23_6_0" dir="r" state="M"/>
    <connection from="24_23" to="23_14" fromLane="0" toLane="0" via=":23_7_0" dir="s" state="M"/>
    <connection from="24_23" to="23_e23" fromLane="1" toLane="1" via=":23_8_0" dir="l" state="m"/>
    <connection from="2_1" to="1_e1" fromLane="0" toLane="0" via=":1_0_0" dir="s" state="M"/>
    <connection from="2_1" to="1_3" fromLane="1" toLane="1" via=":1_1_0" dir="l" state="m"/>
    <connection from="2_6" to="6_5" fromLane="0" toLane="0" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="O"/>
    <connection from="2_6" to="6_8" fromLane="0" toLane="0" via=":6_1_0" tl="6" linkIndex="1" dir="s" state="O"/>
    <connection from="2_6" to="6_8" fromLane="1" toLane="1" via=":6_1_1" tl="6" linkIndex="2" dir="s" state="O"/>
    <connection from="3_1" to="1_2" fromLane="0" toLane="0" via=":1_2_0" dir="r" state="m"/>
    <connection from="3_1" to="1_e1" fromLane="1" toLane="1" via=":1_3_0" dir="l" state="m"/>
    <connection from="3_12" to="12_13" fromLane="0" toLane="0" via=":12_0_0" tl="12" linkIndex="0" dir="s" state="O"/>
    <connection from="3_12" to="12_13" fromLane="1" toLane="1" via=":12_0_1" tl="12" linkIndex="1" dir="s" state="O"/>
    <connection from="3_12" to="12_11" fromLane="1" toLane="1" via=":12_2_0" tl="12" linkIndex="2" dir="l" state="o"/>
    <connection from="3_4" to="4_11" fromLane="0" toLane="0" via=":4_6_0" tl="4" linkIndex="6" dir="r" state="O"/>
    <connection from="3_4" to="4_5" fromLane="0" toLane="0" via=":4_7_0" tl="4" linkIndex="7" dir="s" state="O"/>
    <connection from="3_4" to="4_5" fromLane="1" toLane="1" via=":4_7_1" tl="4" linkIndex="8" dir="s" state="O"/>
    <connection from="4_11" to="11_12" fromLane="0" toLane="0" via=":11_0_0" tl="11" linkIndex="0" dir="r" state="O"/>
    <connection from="4_11" to="11_14" fromLane="0" toLane="0" via=":11_1_0" tl="11" linkIndex="1" dir="s" state="O"/>
    <connection from="4_11" to="11_10" fromLane="1" toLane="1" via=":11_2_0" tl="11" linkIndex="2" dir="l" state="o"/>
    <connection from="4_3" to="3_1" fromLane="0" toLane="0" via=":3_3_0" dir="r" state="m"/>
    <connection from="4_3" to="3_e3" fromLane="0" toLane="0" via=":3_4_0" dir="s" state="m"/>
    <connection from="4_3" to="3_12" fromLane="1" toLane="1" via=":3_5_0" dir="l" state="m"/>
    <connection from="4_5" to="5_9" fromLane="0" toLane="0" via=":5_9_0" dir="r" state="m"/>
    <connection from="4_5" to="5_6" fromLane="0" toLane="0" via=":5_10_0" dir="s" state="m"/>
    <connection from="4_5" to="5_e5" fromLane="1" toLane="1" via=":5_11_0" dir="l" state="m"/>
    <connection from="5_4" to="4_3" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="s" state="O"/>
    <connection from="5_4" to="4_3" fromLane="1" toLane="1" via=":4_0_1" tl="4" linkIndex="1" dir="s" state="O"/>
    <connection from="5_4" to="4_11" fromLane="1" toLane="1" via=":4_2_0" tl="4" linkIndex="2" dir="l" state="o"/>
    <connection from="5_6" to="6_8" fromLane="0" toLane="0" via=":6_6_0" tl="6" linkIndex="6" dir="r" state="o"/>
    <connection from="5_6" to="6_8" fromLane="1" toLane="1" via=":6_6_1" tl="6" linkIndex="7" dir="r" state="o"/>
    <connection from="5_6" to="6_2" fromLane="1" toLane="1" via=":6_8_0" tl="6" linkIndex="8" dir="l" state="o"/>
    <connection from="5_9" to="9_10" fromLane="0" toLane="0" via=":9_0_0" tl="9" linkIndex="0" dir="s" state="O"/>
    <connection from="5_9" to="9_10" fromLane="1" toLane="1" via=":9_0_1" tl="9" linkIndex="1" dir="s" state="O"/>
    <connection from="5_9" to="9_8" fromLane="1" toLane="1" via=":9_2_0" tl="9" linkIndex="2" dir="l" state="o"/>
    <connection from="6_2" to="2_e2" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="m"/>
    <connection from="6_2" to="2_1" fromLane="1" toLane="1" via=":2_3_0" dir="l" state="m"/>
    <connection from="6_5" to="5_e5" fromLane="0" toLane="0" via=":5_3_0" dir="r" state="m"/>
    <connection from="6_5" to="5_4" fromLane="0" toLane="0" via=":5_4_0" dir="s" state="m"/>
    <connection from="6_5" to="5_9" fromLane="1" toLane="1" via=":5_5_0" dir="l" state="m"/>
    <connection from="6_8" to="8_9" fromLane="0" toLane="0" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="O"/>
    <connection from="6_8" to="8_16" fromLane="0" toLane="0" via=":8_1_0" tl="8" linkIndex="1" dir="s" state="O"/>
    <connection from="6_8" to="8_7" fromLane="1" toLane="1" via=":8_2_0" tl="8" linkIndex="2" dir="l" state="o"/>
    <connection from="7_18" to="18_16" fromLane="0" toLane="0" via=":18_0_0" tl="18" linkIndex="0" dir="r" state="O"/>
    <connection from="7_18" to="18_20" fromLane="0" toLane="0" via=":18_1_0" tl="18" linkIndex="1" dir="s" state="O"/>
    <connection from="7_18" to="18_20" fromLane="1" toLane="1" via=":18_1_1" tl="18" linkIndex="2" dir="s" state="O"/>
    <connection from="7_8" to="8_6" fromLane="0" toLane="0" via=":8_3_0" tl="8" linkIndex="3" dir="r" state="o"/>
    <connection from="7_8" to="8_9" fromLane="0" toLane="0" via=":8_4_0" tl="8" linkIndex="4" dir="s" state="o"/>
    <connection from="7_8" to="8_16" fromLane="1" toLane="1" via=":8_5_0" tl="8" linkIndex="5" dir="l" state="o"/>
    <connection from="8_16" to="16_10" fromLane="0" toLane="0" via=":16_0_0" tl="16" linkIndex="0" dir="r" state="O"/>
    <connection from="8_16" to="16_17" fromLane="0" toLane="0" via=":16_1_0" tl="16" linkIndex="1" dir="s" state="O"/>
    <connection from="8_16" to="16_18" fromLane="1" toLane="1" via=":16_2_0" tl="16" linkIndex="2" dir="l" state="o"/>
    <connection from="8_6" to="6_2" fromLane="0" toLane="0" via=":6_3_0" tl="6" linkIndex="3" dir="s" state="O"/>
    <connection from="8_6" to="6_2" fromLane="1" toLane="1" via=":6_3_1" tl="6" linkIndex="4" dir="s" state="O"/>
    <connection from="8_6" to="6_5" fromLane="1" toLane="1" via=":6_5_0" tl="6" linkIndex="5" dir="l" state="o"/>
    <connection from="8_7" to="7_18" fromLane="0" toLane="0" via=":7_5_0" dir="r" state="m"/>
    <connection from="8_7" to="7_e7" fromLane="1" toLane="1" via=":7_6_0" dir="l" state="m"/>
    <connection from="8_9" to="9_5" fromLane="0" toLane="0" via=":9_3_0" tl="9" linkIndex="3" dir="r" state="o"/>
    <connection from="8_9" to="9_5" fromLane="1" toLane="1" via=":9_3_1" tl="9" linkIndex="4" dir="r" state="o"/>
    <connection from="8_9" to="9_10" fromLane="1" toLane="1" via=":9_5_0" tl="9" linkIndex="5" dir="l" state="o"/>
    <connection from="9_10" to="10_11" fromLane="0" toLane="0" via=":10_0_0" tl="10" linkIndex="0" dir="r" state="O"/>
    <connection from="9_10" to="10_15" fromLane="0" toLane="0" via=":10_1_0" tl="10" linkIndex="1" dir="s" state="O"/>
    <connection from="9_10" to="10_17" fromLane="1" toLane="1" via=":10_2_0" tl="10" linkIndex="2" dir="L" state="o"/>
    <connection from="9_10" to="10_16" fromLane="1" toLane="1" via=":10_3_0" tl="10" linkIndex="3" dir="l" state="o"/>
    <connection from="9_5" to="5_6" fromLane="0" toLane="0" via=":5_6_0" dir="r" state="M"/>
    <connection from="9_5" to="5_e5" fromLane="0" toLane="0" via=":5_7_0" dir="s" state="M"/>
    <connection from="9_5" to="5_4" fromLane="1" toLane="1" via=":5_8_0" dir="l" state="m"/>
    <connection from="9_8" to="8_16" fromLane="0" toLane="0" via=":8_9_0" tl="8" linkIndex="9" dir="r" state="o"/>
    <connection from="9_8" to="8_7" fromLane="0" toLane="0" via=":8_10_0" tl="8" linkIndex="10" dir="s" state="o"/>
    <connection from="9_8" to="8_6" fromLane="1" toLane="1" via=":8_11_0" tl="8" linkIndex="11" dir="l" state="o"/>
    <connection from="e13_13" to="13_24" fromLane="0" toLane="0" via=":13_5_0" dir="s" state="M"/>
    <connection from="e13_13" to="13_12" fromLane="1" toLane="1" via=":13_6_0" dir="l" state="m"/>
    <connection from="e1_1" to="1_3" fromLane="0" toLane="0" via=":1_4_0" dir="r" state="M"/>
    <connection from="e1_1" to="1_2" fromLane="0" toLane="0" via=":1_5_0" dir="s" state="M"/>
    <connection from="e1_1" to="1_2" fromLane="1" toLane="1" via=":1_5_1" dir="s" state="M"/>
    <connection from="e23_23" to="23_24" fromLane="0" toLane="0" via=":23_9_0" dir="r" state="m"/>
    <connection from="e23_23" to="23_22" fromLane="0" toLane="0" via=":23_10_0" dir="s" state="m"/>
    <connection from="e23_23" to="23_14" fromLane="1" toLane="1" via=":23_11_0" dir="l" state="m"/>
    <connection from="e2_2" to="2_1" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="e2_2" to="2_6" fromLane="1" toLane="1" via=":2_1_0" dir="l" state="m"/>
    <connection from="e3_3" to="3_12" fromLane="0" toLane="0" via=":3_9_0" dir="r" state="m"/>
    <connection from="e3_3" to="3_4" fromLane="0" toLane="0" via=":3_10_0" dir="s" state="m"/>
    <connection from="e3_3" to="3_1" fromLane="1" toLane="1" via=":3_11_0" dir="l" state="m"/>
    <connection from="e5_5" to="5_4" fromLane="0" toLane="0" via=":5_0_0" dir="r" state="M"/>
    <connection from="e5_5" to="5_9" fromLane="0" toLane="0" via=":5_1_0" dir="s" state="M"/>
    <connection from="e5_5" to="5_6" fromLane="1" toLane="1" via=":5_2_0" dir="l" state="m"/>
    <connection from="e7_7" to="7_8" fromLane="0" toLane="0" via=":7_0_0" dir="r" state="M"/>
    <connection from="e7_7" to="7_18" fromLane="0" toLane="0" via=":7_1_0" dir="s" state="M"/>
    <connection from="e7_7" to="7_18" fromLane="1" toLane="1" via=":7_1_1" dir="s" state="M"/>

    <connection from=":1_0" to="1_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="1_3" fromLane="0" toLane="1" via=":1_7_0" dir="l" state="m"/>
    <connection from=":1_7" to="1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_2" to="1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_3" to="1_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_4" to="1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_5" to="1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_0" to="10_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_1" to="10_15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_2" to="10_17" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":10_3" to="10_16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_4" to="10_9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_5" to="10_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_6" to="10_15" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":10_7" to="10_17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_8" to="10_16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_9" to="10_9" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":10_10" to="10_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_11" to="10_15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_12" to="10_17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_13" to="10_16" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":10_14" to="10_9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_15" to="10_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_16" to="10_15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_17" to="10_17" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":10_18" to="10_16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_19" to="10_9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_0" to="11_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="11_14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_2" to="11_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_3" to="11_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_4" to="11_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_5" to="11_14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_6" to="11_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_7" to="11_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_8" to="11_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_9" to="11_14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_10" to="11_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_11" to="11_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_0" to="12_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_0" to="12_13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":12_2" to="12_11" fromLane="0" toLane="1" via=":12_9_0" dir="l" state="m"/>
    <connection from=":12_9" to="12_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_3" to="12_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_3" to="12_3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":12_5" to="12_13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_6" to="12_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_7" to="12_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_7" to="12_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13_0" to="13_e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="13_24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":13_2" to="13_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_3" to="13_e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_3" to="13_e13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13_5" to="13_24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_6" to="13_12" fromLane="0" toLane="1" via=":13_7_0" dir="l" state="m"/>
    <connection from=":13_7" to="13_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_0" to="14_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_0" to="14_23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":14_2" to="14_15" fromLane="0" toLane="1" via=":14_9_0" dir="l" state="m"/>
    <connection from=":14_9" to="14_15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_3" to="14_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_3" to="14_11" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":14_5" to="14_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_6" to="14_15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_7" to="14_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_7" to="14_11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_0" to="15_14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_1" to="15_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_2" to="15_19" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_3" to="15_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_4" to="15_14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_5" to="15_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_6" to="15_19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_7" to="15_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_8" to="15_14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_9" to="15_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_10" to="15_19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_11" to="15_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_0" to="16_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="16_17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_2" to="16_18" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_3" to="16_8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_4" to="16_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_5" to="16_17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_6" to="16_18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_7" to="16_8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_8" to="16_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_9" to="16_17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_10" to="16_18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_11" to="16_8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_0" to="17_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="17_19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_1" to="17_19" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":17_3" to="17_16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_3" to="17_16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":17_5" to="17_10" fromLane="0" toLane="1" via=":17_9_0" dir="l" state="m"/>
    <connection from=":17_9" to="17_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_6" to="17_19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_6" to="17_19" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":17_8" to="17_16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":18_0" to="18_16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_1" to="18_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_1" to="18_20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":18_3" to="18_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_3" to="18_7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":18_5" to="18_16" fromLane="0" toLane="1" via=":18_9_0" dir="l" state="m"/>
    <connection from=":18_9" to="18_16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":18_6" to="18_20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_6" to="18_20" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":18_8" to="18_7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_0" to="19_15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="19_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_1" to="19_20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_3" to="19_17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_3" to="19_17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_5" to="19_15" fromLane="0" toLane="1" via=":19_9_0" dir="l" state="m"/>
    <connection from=":19_9" to="19_15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_6" to="19_20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_6" to="19_20" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":19_8" to="19_17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_0" to="2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="2_6" fromLane="0" toLane="1" via=":2_7_0" dir="l" state="m"/>
    <connection from=":2_7" to="2_6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_2" to="2_e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_4" to="2_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="2_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="2_e2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20_0" to="20_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_1" to="20_21" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":20_2" to="20_18" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_3" to="20_19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_4" to="20_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_5" to="20_21" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":20_6" to="20_18" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":20_7" to="20_19" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":20_8" to="20_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_9" to="20_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_10" to="20_18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_11" to="20_19" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":21_0" to="21_24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_0" to="21_24" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":21_2" to="21_20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":21_3" to="21_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_4" to="21_24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_4" to="21_24" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21_6" to="21_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_6" to="21_20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21_8" to="21_22" fromLane="0" toLane="1" via=":21_9_0" dir="l" state="m"/>
    <connection from=":21_9" to="21_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_0" to="22_23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_1" to="22_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_2" to="22_20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_3" to="22_15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_4" to="22_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_5" to="22_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_6" to="22_20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_7" to="22_15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_8" to="22_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_9" to="22_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_10" to="22_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_11" to="22_15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_0" to="23_e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_1" to="23_24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_2" to="23_22" fromLane="0" toLane="1" via=":23_12_0" dir="l" state="m"/>
    <connection from=":23_12" to="23_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_3" to="23_14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_4" to="23_e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_5" to="23_24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_6" to="23_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_7" to="23_14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_8" to="23_e23" fromLane="0" toLane="1" via=":23_13_0" dir="l" state="m"/>
    <connection from=":23_13" to="23_e23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_9" to="23_24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_10" to="23_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_11" to="23_14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":24_0" to="24_13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24_0" to="24_13" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":24_2" to="24_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":24_3" to="24_23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24_4" to="24_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_4" to="24_13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":24_6" to="24_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_6" to="24_21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":24_8" to="24_23" fromLane="0" toLane="1" via=":24_9_0" dir="l" state="m"/>
    <connection from=":24_9" to="24_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_0" to="3_e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_1" to="3_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_2" to="3_4" fromLane="0" toLane="1" via=":3_12_0" dir="l" state="m"/>
    <connection from=":3_12" to="3_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_3" to="3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_4" to="3_e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="3_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_6" to="3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_7" to="3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_8" to="3_e3" fromLane="0" toLane="1" via=":3_13_0" dir="l" state="m"/>
    <connection from=":3_13" to="3_e3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_9" to="3_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_10" to="3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_11" to="3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_0" to="4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_0" to="4_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_2" to="4_11" fromLane="0" toLane="1" via=":4_9_0" dir="l" state="m"/>
    <connection from=":4_9" to="4_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_3" to="4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_3" to="4_5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":4_5" to="4_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_6" to="4_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_7" to="4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_7" to="4_5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_0" to="5_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_1" to="5_9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_2" to="5_6" fromLane="0" toLane="1" via=":5_12_0" dir="l" state="m"/>
    <connection from=":5_12" to="5_6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":5_3" to="5_e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_4" to="5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_5" to="5_9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":5_6" to="5_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_7" to="5_e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_8" to="5_4" fromLane="0" toLane="1" via=":5_13_0" dir="l" state="m"/>
    <connection from=":5_13" to="5_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":5_9" to="5_9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_10" to="5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_11" to="5_e5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_0" to="6_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="6_8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_1" to="6_8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_3" to="6_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_3" to="6_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_5" to="6_5" fromLane="0" toLane="1" via=":6_9_0" dir="l" state="m"/>
    <connection from=":6_9" to="6_5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_6" to="6_8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_6" to="6_8" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":6_8" to="6_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_0" to="7_8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_1" to="7_18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_1" to="7_18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_3" to="7_e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_4" to="7_8" fromLane="0" toLane="1" via=":7_7_0" dir="l" state="m"/>
    <connection from=":7_7" to="7_8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_5" to="7_18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_6" to="7_e7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_0" to="8_9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="8_16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_2" to="8_7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_3" to="8_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_4" to="8_9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="8_16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_6" to="8_7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_7" to="8_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_8" to="8_9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_9" to="8_16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_10" to="8_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_11" to="8_6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_0" to="9_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_0" to="9_10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_2" to="9_8" fromLane="0" toLane="1" via=":9_9_0" dir="l" state="m"/>
    <connection from=":9_9" to="9_8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_3" to="9_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_3" to="9_5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":9_5" to="9_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_6" to="9_8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_7" to="9_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_7" to="9_5" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
