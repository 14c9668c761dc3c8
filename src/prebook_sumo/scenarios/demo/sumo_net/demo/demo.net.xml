<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T11:15:28.324354+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="sumo_net/demo/demo.net.xml"/>
    </input>

    <output>
        <output-file value="sumo_net/demo/demo.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <remove-edges.explicit value="A0B0,B30A30,H30I30,I0H0"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <no-turnarounds.except-deadend value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,2400.00" origBoundary="0.00,0.00,2000.00,2400.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="7.20,81.60 4.75,81.95 3.00,83.00 1.95,84.75 1.60,87.20"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="11.18" length="11.20" shape="1.60,76.00 1.60,87.20"/>
    </edge>
    <edge id=":A10_0" function="internal">
        <lane id=":A10_0_0" index="0" speed="6.51" length="9.03" shape="7.20,801.60 4.75,801.95 3.00,803.00 1.95,804.75 1.60,807.20"/>
    </edge>
    <edge id=":A10_1" function="internal">
        <lane id=":A10_1_0" index="0" speed="6.51" length="9.03" shape="1.60,792.80 1.95,795.25 3.00,797.00 4.75,798.05 7.20,798.40"/>
    </edge>
    <edge id=":A10_2" function="internal">
        <lane id=":A10_2_0" index="0" speed="11.18" length="14.40" shape="1.60,792.80 1.60,807.20"/>
    </edge>
    <edge id=":A11_0" function="internal">
        <lane id=":A11_0_0" index="0" speed="6.51" length="9.03" shape="7.20,881.60 4.75,881.95 3.00,883.00 1.95,884.75 1.60,887.20"/>
    </edge>
    <edge id=":A11_1" function="internal">
        <lane id=":A11_1_0" index="0" speed="11.18" length="11.20" shape="1.60,876.00 1.60,887.20"/>
    </edge>
    <edge id=":A12_0" function="internal">
        <lane id=":A12_0_0" index="0" speed="6.51" length="9.03" shape="1.60,952.80 1.95,955.25 3.00,957.00 4.75,958.05 7.20,958.40"/>
    </edge>
    <edge id=":A12_1" function="internal">
        <lane id=":A12_1_0" index="0" speed="11.18" length="11.20" shape="1.60,952.80 1.60,964.00"/>
    </edge>
    <edge id=":A13_0" function="internal">
        <lane id=":A13_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1041.60 4.75,1041.95 3.00,1043.00 1.95,1044.75 1.60,1047.20"/>
    </edge>
    <edge id=":A13_1" function="internal">
        <lane id=":A13_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1036.00 1.60,1047.20"/>
    </edge>
    <edge id=":A14_0" function="internal">
        <lane id=":A14_0_0" index="0" speed="6.51" length="9.03" shape="1.60,1112.80 1.95,1115.25 3.00,1117.00 4.75,1118.05 7.20,1118.40"/>
    </edge>
    <edge id=":A14_1" function="internal">
        <lane id=":A14_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1112.80 1.60,1124.00"/>
    </edge>
    <edge id=":A15_0" function="internal">
        <lane id=":A15_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1201.60 4.75,1201.95 3.00,1203.00 1.95,1204.75 1.60,1207.20"/>
    </edge>
    <edge id=":A15_1" function="internal">
        <lane id=":A15_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1196.00 1.60,1207.20"/>
    </edge>
    <edge id=":A16_0" function="internal">
        <lane id=":A16_0_0" index="0" speed="6.51" length="9.03" shape="1.60,1272.80 1.95,1275.25 3.00,1277.00 4.75,1278.05 7.20,1278.40"/>
    </edge>
    <edge id=":A16_1" function="internal">
        <lane id=":A16_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1272.80 1.60,1284.00"/>
    </edge>
    <edge id=":A17_0" function="internal">
        <lane id=":A17_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1361.60 4.75,1361.95 3.00,1363.00 1.95,1364.75 1.60,1367.20"/>
    </edge>
    <edge id=":A17_1" function="internal">
        <lane id=":A17_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1356.00 1.60,1367.20"/>
    </edge>
    <edge id=":A18_0" function="internal">
        <lane id=":A18_0_0" index="0" speed="6.51" length="9.03" shape="1.60,1432.80 1.95,1435.25 3.00,1437.00 4.75,1438.05 7.20,1438.40"/>
    </edge>
    <edge id=":A18_1" function="internal">
        <lane id=":A18_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1432.80 1.60,1444.00"/>
    </edge>
    <edge id=":A19_0" function="internal">
        <lane id=":A19_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1521.60 4.75,1521.95 3.00,1523.00 1.95,1524.75 1.60,1527.20"/>
    </edge>
    <edge id=":A19_1" function="internal">
        <lane id=":A19_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1516.00 1.60,1527.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="1.60,152.80 1.95,155.25 3.00,157.00 4.75,158.05 7.20,158.40"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="11.18" length="11.20" shape="1.60,152.80 1.60,164.00"/>
    </edge>
    <edge id=":A20_0" function="internal">
        <lane id=":A20_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1601.60 4.75,1601.95 3.00,1603.00 1.95,1604.75 1.60,1607.20"/>
    </edge>
    <edge id=":A20_1" function="internal">
        <lane id=":A20_1_0" index="0" speed="6.51" length="9.03" shape="1.60,1592.80 1.95,1595.25 3.00,1597.00 4.75,1598.05 7.20,1598.40"/>
    </edge>
    <edge id=":A20_2" function="internal">
        <lane id=":A20_2_0" index="0" speed="11.18" length="14.40" shape="1.60,1592.80 1.60,1607.20"/>
    </edge>
    <edge id=":A21_0" function="internal">
        <lane id=":A21_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1681.60 4.75,1681.95 3.00,1683.00 1.95,1684.75 1.60,1687.20"/>
    </edge>
    <edge id=":A21_1" function="internal">
        <lane id=":A21_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1676.00 1.60,1687.20"/>
    </edge>
    <edge id=":A22_0" function="internal">
        <lane id=":A22_0_0" index="0" speed="6.51" length="9.03" shape="1.60,1752.80 1.95,1755.25 3.00,1757.00 4.75,1758.05 7.20,1758.40"/>
    </edge>
    <edge id=":A22_1" function="internal">
        <lane id=":A22_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1752.80 1.60,1764.00"/>
    </edge>
    <edge id=":A23_0" function="internal">
        <lane id=":A23_0_0" index="0" speed="6.51" length="9.03" shape="7.20,1841.60 4.75,1841.95 3.00,1843.00 1.95,1844.75 1.60,1847.20"/>
    </edge>
    <edge id=":A23_1" function="internal">
        <lane id=":A23_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1836.00 1.60,1847.20"/>
    </edge>
    <edge id=":A24_0" function="internal">
        <lane id=":A24_0_0" index="0" speed="6.51" length="9.03" shape="1.60,1912.80 1.95,1915.25 3.00,1917.00 4.75,1918.05 7.20,1918.40"/>
    </edge>
    <edge id=":A24_1" function="internal">
        <lane id=":A24_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1912.80 1.60,1924.00"/>
    </edge>
    <edge id=":A25_0" function="internal">
        <lane id=":A25_0_0" index="0" speed="6.51" length="9.03" shape="7.20,2001.60 4.75,2001.95 3.00,2003.00 1.95,2004.75 1.60,2007.20"/>
    </edge>
    <edge id=":A25_1" function="internal">
        <lane id=":A25_1_0" index="0" speed="11.18" length="11.20" shape="1.60,1996.00 1.60,2007.20"/>
    </edge>
    <edge id=":A26_0" function="internal">
        <lane id=":A26_0_0" index="0" speed="6.51" length="9.03" shape="1.60,2072.80 1.95,2075.25 3.00,2077.00 4.75,2078.05 7.20,2078.40"/>
    </edge>
    <edge id=":A26_1" function="internal">
        <lane id=":A26_1_0" index="0" speed="11.18" length="11.20" shape="1.60,2072.80 1.60,2084.00"/>
    </edge>
    <edge id=":A27_0" function="internal">
        <lane id=":A27_0_0" index="0" speed="6.51" length="9.03" shape="7.20,2161.60 4.75,2161.95 3.00,2163.00 1.95,2164.75 1.60,2167.20"/>
    </edge>
    <edge id=":A27_1" function="internal">
        <lane id=":A27_1_0" index="0" speed="11.18" length="11.20" shape="1.60,2156.00 1.60,2167.20"/>
    </edge>
    <edge id=":A28_0" function="internal">
        <lane id=":A28_0_0" index="0" speed="6.51" length="9.03" shape="1.60,2232.80 1.95,2235.25 3.00,2237.00 4.75,2238.05 7.20,2238.40"/>
    </edge>
    <edge id=":A28_1" function="internal">
        <lane id=":A28_1_0" index="0" speed="11.18" length="11.20" shape="1.60,2232.80 1.60,2244.00"/>
    </edge>
    <edge id=":A29_0" function="internal">
        <lane id=":A29_0_0" index="0" speed="6.51" length="9.03" shape="7.20,2321.60 4.75,2321.95 3.00,2323.00 1.95,2324.75 1.60,2327.20"/>
    </edge>
    <edge id=":A29_1" function="internal">
        <lane id=":A29_1_0" index="0" speed="11.18" length="11.20" shape="1.60,2316.00 1.60,2327.20"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="7.20,241.60 4.75,241.95 3.00,243.00 1.95,244.75 1.60,247.20"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="11.18" length="11.20" shape="1.60,236.00 1.60,247.20"/>
    </edge>
    <edge id=":A30_0" function="internal">
        <lane id=":A30_0_0" index="0" speed="3.90" length="2.58" shape="1.60,2396.80 1.70,2397.50 2.00,2398.00 2.50,2398.30 3.20,2398.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" shape="1.60,312.80 1.95,315.25 3.00,317.00 4.75,318.05 7.20,318.40"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="11.18" length="11.20" shape="1.60,312.80 1.60,324.00"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="6.51" length="9.03" shape="7.20,401.60 4.75,401.95 3.00,403.00 1.95,404.75 1.60,407.20"/>
    </edge>
    <edge id=":A5_1" function="internal">
        <lane id=":A5_1_0" index="0" speed="11.18" length="11.20" shape="1.60,396.00 1.60,407.20"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="6.51" length="9.03" shape="1.60,472.80 1.95,475.25 3.00,477.00 4.75,478.05 7.20,478.40"/>
    </edge>
    <edge id=":A6_1" function="internal">
        <lane id=":A6_1_0" index="0" speed="11.18" length="11.20" shape="1.60,472.80 1.60,484.00"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="6.51" length="9.03" shape="7.20,561.60 4.75,561.95 3.00,563.00 1.95,564.75 1.60,567.20"/>
    </edge>
    <edge id=":A7_1" function="internal">
        <lane id=":A7_1_0" index="0" speed="11.18" length="11.20" shape="1.60,556.00 1.60,567.20"/>
    </edge>
    <edge id=":A8_0" function="internal">
        <lane id=":A8_0_0" index="0" speed="6.51" length="9.03" shape="1.60,632.80 1.95,635.25 3.00,637.00 4.75,638.05 7.20,638.40"/>
    </edge>
    <edge id=":A8_1" function="internal">
        <lane id=":A8_1_0" index="0" speed="11.18" length="11.20" shape="1.60,632.80 1.60,644.00"/>
    </edge>
    <edge id=":A9_0" function="internal">
        <lane id=":A9_0_0" index="0" speed="6.51" length="9.03" shape="7.20,721.60 4.75,721.95 3.00,723.00 1.95,724.75 1.60,727.20"/>
    </edge>
    <edge id=":A9_1" function="internal">
        <lane id=":A9_1_0" index="0" speed="11.18" length="11.20" shape="1.60,716.00 1.60,727.20"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="248.40,7.20 248.05,4.75 247.00,3.00 245.25,1.95 242.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="7.33" length="11.73" shape="248.40,7.20 248.75,3.35 249.80,0.60 251.55,-1.05 254.00,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1.60 242.80,1.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="248.40,87.20 248.05,84.75 247.00,83.00 245.25,81.95 242.80,81.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="11.18" length="11.20" shape="248.40,87.20 248.40,76.00"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="11.18" length="11.20" shape="254.00,81.60 242.80,81.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="4.11" shape="254.00,81.60 251.55,81.25 250.15,80.41"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="4.93" shape="250.15,80.41 249.80,80.20 248.75,78.45 248.40,76.00"/>
    </edge>
    <edge id=":B10_0" function="internal">
        <lane id=":B10_0_0" index="0" speed="6.51" length="9.03" shape="248.40,807.20 248.05,804.75 247.00,803.00 245.25,801.95 242.80,801.60"/>
    </edge>
    <edge id=":B10_1" function="internal">
        <lane id=":B10_1_0" index="0" speed="11.18" length="14.40" shape="248.40,807.20 248.40,792.80"/>
    </edge>
    <edge id=":B10_2" function="internal">
        <lane id=":B10_2_0" index="0" speed="7.33" length="11.73" shape="248.40,807.20 248.75,803.35 249.80,800.60 251.55,798.95 254.00,798.40"/>
    </edge>
    <edge id=":B10_3" function="internal">
        <lane id=":B10_3_0" index="0" speed="11.18" length="11.20" shape="254.00,801.60 242.80,801.60"/>
    </edge>
    <edge id=":B10_4" function="internal">
        <lane id=":B10_4_0" index="0" speed="7.33" length="2.51" shape="254.00,801.60 251.55,801.05"/>
    </edge>
    <edge id=":B10_7" function="internal">
        <lane id=":B10_7_0" index="0" speed="7.33" length="9.21" shape="251.55,801.05 249.80,799.40 248.75,796.65 248.40,792.80"/>
    </edge>
    <edge id=":B10_5" function="internal">
        <lane id=":B10_5_0" index="0" speed="6.51" length="9.03" shape="242.80,798.40 245.25,798.05 247.00,797.00 248.05,795.25 248.40,792.80"/>
    </edge>
    <edge id=":B10_6" function="internal">
        <lane id=":B10_6_0" index="0" speed="11.18" length="11.20" shape="242.80,798.40 254.00,798.40"/>
    </edge>
    <edge id=":B11_0" function="internal">
        <lane id=":B11_0_0" index="0" speed="6.51" length="9.03" shape="248.40,887.20 248.05,884.75 247.00,883.00 245.25,881.95 242.80,881.60"/>
    </edge>
    <edge id=":B11_1" function="internal">
        <lane id=":B11_1_0" index="0" speed="11.18" length="11.20" shape="248.40,887.20 248.40,876.00"/>
    </edge>
    <edge id=":B11_2" function="internal">
        <lane id=":B11_2_0" index="0" speed="11.18" length="11.20" shape="254.00,881.60 242.80,881.60"/>
    </edge>
    <edge id=":B11_3" function="internal">
        <lane id=":B11_3_0" index="0" speed="6.51" length="4.11" shape="254.00,881.60 251.55,881.25 250.15,880.41"/>
    </edge>
    <edge id=":B11_4" function="internal">
        <lane id=":B11_4_0" index="0" speed="6.51" length="4.93" shape="250.15,880.41 249.80,880.20 248.75,878.45 248.40,876.00"/>
    </edge>
    <edge id=":B12_0" function="internal">
        <lane id=":B12_0_0" index="0" speed="11.18" length="11.20" shape="248.40,964.00 248.40,952.80"/>
    </edge>
    <edge id=":B12_1" function="internal">
        <lane id=":B12_1_0" index="0" speed="6.51" length="4.11" shape="248.40,964.00 248.75,961.55 249.59,960.15"/>
    </edge>
    <edge id=":B12_4" function="internal">
        <lane id=":B12_4_0" index="0" speed="6.51" length="4.93" shape="249.59,960.15 249.80,959.80 251.55,958.75 254.00,958.40"/>
    </edge>
    <edge id=":B12_2" function="internal">
        <lane id=":B12_2_0" index="0" speed="6.51" length="9.03" shape="242.80,958.40 245.25,958.05 247.00,957.00 248.05,955.25 248.40,952.80"/>
    </edge>
    <edge id=":B12_3" function="internal">
        <lane id=":B12_3_0" index="0" speed="11.18" length="11.20" shape="242.80,958.40 254.00,958.40"/>
    </edge>
    <edge id=":B13_0" function="internal">
        <lane id=":B13_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1047.20 248.05,1044.75 247.00,1043.00 245.25,1041.95 242.80,1041.60"/>
    </edge>
    <edge id=":B13_1" function="internal">
        <lane id=":B13_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1047.20 248.40,1036.00"/>
    </edge>
    <edge id=":B13_2" function="internal">
        <lane id=":B13_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1041.60 242.80,1041.60"/>
    </edge>
    <edge id=":B13_3" function="internal">
        <lane id=":B13_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1041.60 251.55,1041.25 250.15,1040.41"/>
    </edge>
    <edge id=":B13_4" function="internal">
        <lane id=":B13_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1040.41 249.80,1040.20 248.75,1038.45 248.40,1036.00"/>
    </edge>
    <edge id=":B14_0" function="internal">
        <lane id=":B14_0_0" index="0" speed="11.18" length="11.20" shape="248.40,1124.00 248.40,1112.80"/>
    </edge>
    <edge id=":B14_1" function="internal">
        <lane id=":B14_1_0" index="0" speed="6.51" length="4.11" shape="248.40,1124.00 248.75,1121.55 249.59,1120.15"/>
    </edge>
    <edge id=":B14_4" function="internal">
        <lane id=":B14_4_0" index="0" speed="6.51" length="4.93" shape="249.59,1120.15 249.80,1119.80 251.55,1118.75 254.00,1118.40"/>
    </edge>
    <edge id=":B14_2" function="internal">
        <lane id=":B14_2_0" index="0" speed="6.51" length="9.03" shape="242.80,1118.40 245.25,1118.05 247.00,1117.00 248.05,1115.25 248.40,1112.80"/>
    </edge>
    <edge id=":B14_3" function="internal">
        <lane id=":B14_3_0" index="0" speed="11.18" length="11.20" shape="242.80,1118.40 254.00,1118.40"/>
    </edge>
    <edge id=":B15_0" function="internal">
        <lane id=":B15_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1207.20 248.05,1204.75 247.00,1203.00 245.25,1201.95 242.80,1201.60"/>
    </edge>
    <edge id=":B15_1" function="internal">
        <lane id=":B15_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1207.20 248.40,1196.00"/>
    </edge>
    <edge id=":B15_2" function="internal">
        <lane id=":B15_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1201.60 242.80,1201.60"/>
    </edge>
    <edge id=":B15_3" function="internal">
        <lane id=":B15_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1201.60 251.55,1201.25 250.15,1200.41"/>
    </edge>
    <edge id=":B15_4" function="internal">
        <lane id=":B15_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1200.41 249.80,1200.20 248.75,1198.45 248.40,1196.00"/>
    </edge>
    <edge id=":B16_0" function="internal">
        <lane id=":B16_0_0" index="0" speed="11.18" length="11.20" shape="248.40,1284.00 248.40,1272.80"/>
    </edge>
    <edge id=":B16_1" function="internal">
        <lane id=":B16_1_0" index="0" speed="6.51" length="4.11" shape="248.40,1284.00 248.75,1281.55 249.59,1280.15"/>
    </edge>
    <edge id=":B16_4" function="internal">
        <lane id=":B16_4_0" index="0" speed="6.51" length="4.93" shape="249.59,1280.15 249.80,1279.80 251.55,1278.75 254.00,1278.40"/>
    </edge>
    <edge id=":B16_2" function="internal">
        <lane id=":B16_2_0" index="0" speed="6.51" length="9.03" shape="242.80,1278.40 245.25,1278.05 247.00,1277.00 248.05,1275.25 248.40,1272.80"/>
    </edge>
    <edge id=":B16_3" function="internal">
        <lane id=":B16_3_0" index="0" speed="11.18" length="11.20" shape="242.80,1278.40 254.00,1278.40"/>
    </edge>
    <edge id=":B17_0" function="internal">
        <lane id=":B17_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1367.20 248.05,1364.75 247.00,1363.00 245.25,1361.95 242.80,1361.60"/>
    </edge>
    <edge id=":B17_1" function="internal">
        <lane id=":B17_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1367.20 248.40,1356.00"/>
    </edge>
    <edge id=":B17_2" function="internal">
        <lane id=":B17_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1361.60 242.80,1361.60"/>
    </edge>
    <edge id=":B17_3" function="internal">
        <lane id=":B17_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1361.60 251.55,1361.25 250.15,1360.41"/>
    </edge>
    <edge id=":B17_4" function="internal">
        <lane id=":B17_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1360.41 249.80,1360.20 248.75,1358.45 248.40,1356.00"/>
    </edge>
    <edge id=":B18_0" function="internal">
        <lane id=":B18_0_0" index="0" speed="11.18" length="11.20" shape="248.40,1444.00 248.40,1432.80"/>
    </edge>
    <edge id=":B18_1" function="internal">
        <lane id=":B18_1_0" index="0" speed="6.51" length="4.11" shape="248.40,1444.00 248.75,1441.55 249.59,1440.15"/>
    </edge>
    <edge id=":B18_4" function="internal">
        <lane id=":B18_4_0" index="0" speed="6.51" length="4.93" shape="249.59,1440.15 249.80,1439.80 251.55,1438.75 254.00,1438.40"/>
    </edge>
    <edge id=":B18_2" function="internal">
        <lane id=":B18_2_0" index="0" speed="6.51" length="9.03" shape="242.80,1438.40 245.25,1438.05 247.00,1437.00 248.05,1435.25 248.40,1432.80"/>
    </edge>
    <edge id=":B18_3" function="internal">
        <lane id=":B18_3_0" index="0" speed="11.18" length="11.20" shape="242.80,1438.40 254.00,1438.40"/>
    </edge>
    <edge id=":B19_0" function="internal">
        <lane id=":B19_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1527.20 248.05,1524.75 247.00,1523.00 245.25,1521.95 242.80,1521.60"/>
    </edge>
    <edge id=":B19_1" function="internal">
        <lane id=":B19_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1527.20 248.40,1516.00"/>
    </edge>
    <edge id=":B19_2" function="internal">
        <lane id=":B19_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1521.60 242.80,1521.60"/>
    </edge>
    <edge id=":B19_3" function="internal">
        <lane id=":B19_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1521.60 251.55,1521.25 250.15,1520.41"/>
    </edge>
    <edge id=":B19_4" function="internal">
        <lane id=":B19_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1520.41 249.80,1520.20 248.75,1518.45 248.40,1516.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="11.18" length="11.20" shape="248.40,164.00 248.40,152.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="6.51" length="4.11" shape="248.40,164.00 248.75,161.55 249.59,160.15"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="4.93" shape="249.59,160.15 249.80,159.80 251.55,158.75 254.00,158.40"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="6.51" length="9.03" shape="242.80,158.40 245.25,158.05 247.00,157.00 248.05,155.25 248.40,152.80"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="11.18" length="11.20" shape="242.80,158.40 254.00,158.40"/>
    </edge>
    <edge id=":B20_0" function="internal">
        <lane id=":B20_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1607.20 248.05,1604.75 247.00,1603.00 245.25,1601.95 242.80,1601.60"/>
    </edge>
    <edge id=":B20_1" function="internal">
        <lane id=":B20_1_0" index="0" speed="11.18" length="14.40" shape="248.40,1607.20 248.40,1592.80"/>
    </edge>
    <edge id=":B20_2" function="internal">
        <lane id=":B20_2_0" index="0" speed="7.33" length="11.73" shape="248.40,1607.20 248.75,1603.35 249.80,1600.60 251.55,1598.95 254.00,1598.40"/>
    </edge>
    <edge id=":B20_3" function="internal">
        <lane id=":B20_3_0" index="0" speed="11.18" length="11.20" shape="254.00,1601.60 242.80,1601.60"/>
    </edge>
    <edge id=":B20_4" function="internal">
        <lane id=":B20_4_0" index="0" speed="7.33" length="2.51" shape="254.00,1601.60 251.55,1601.05"/>
    </edge>
    <edge id=":B20_7" function="internal">
        <lane id=":B20_7_0" index="0" speed="7.33" length="9.21" shape="251.55,1601.05 249.80,1599.40 248.75,1596.65 248.40,1592.80"/>
    </edge>
    <edge id=":B20_5" function="internal">
        <lane id=":B20_5_0" index="0" speed="6.51" length="9.03" shape="242.80,1598.40 245.25,1598.05 247.00,1597.00 248.05,1595.25 248.40,1592.80"/>
    </edge>
    <edge id=":B20_6" function="internal">
        <lane id=":B20_6_0" index="0" speed="11.18" length="11.20" shape="242.80,1598.40 254.00,1598.40"/>
    </edge>
    <edge id=":B21_0" function="internal">
        <lane id=":B21_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1687.20 248.05,1684.75 247.00,1683.00 245.25,1681.95 242.80,1681.60"/>
    </edge>
    <edge id=":B21_1" function="internal">
        <lane id=":B21_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1687.20 248.40,1676.00"/>
    </edge>
    <edge id=":B21_2" function="internal">
        <lane id=":B21_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1681.60 242.80,1681.60"/>
    </edge>
    <edge id=":B21_3" function="internal">
        <lane id=":B21_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1681.60 251.55,1681.25 250.15,1680.41"/>
    </edge>
    <edge id=":B21_4" function="internal">
        <lane id=":B21_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1680.41 249.80,1680.20 248.75,1678.45 248.40,1676.00"/>
    </edge>
    <edge id=":B22_0" function="internal">
        <lane id=":B22_0_0" index="0" speed="11.18" length="11.20" shape="248.40,1764.00 248.40,1752.80"/>
    </edge>
    <edge id=":B22_1" function="internal">
        <lane id=":B22_1_0" index="0" speed="6.51" length="4.11" shape="248.40,1764.00 248.75,1761.55 249.59,1760.15"/>
    </edge>
    <edge id=":B22_4" function="internal">
        <lane id=":B22_4_0" index="0" speed="6.51" length="4.93" shape="249.59,1760.15 249.80,1759.80 251.55,1758.75 254.00,1758.40"/>
    </edge>
    <edge id=":B22_2" function="internal">
        <lane id=":B22_2_0" index="0" speed="6.51" length="9.03" shape="242.80,1758.40 245.25,1758.05 247.00,1757.00 248.05,1755.25 248.40,1752.80"/>
    </edge>
    <edge id=":B22_3" function="internal">
        <lane id=":B22_3_0" index="0" speed="11.18" length="11.20" shape="242.80,1758.40 254.00,1758.40"/>
    </edge>
    <edge id=":B23_0" function="internal">
        <lane id=":B23_0_0" index="0" speed="6.51" length="9.03" shape="248.40,1847.20 248.05,1844.75 247.00,1843.00 245.25,1841.95 242.80,1841.60"/>
    </edge>
    <edge id=":B23_1" function="internal">
        <lane id=":B23_1_0" index="0" speed="11.18" length="11.20" shape="248.40,1847.20 248.40,1836.00"/>
    </edge>
    <edge id=":B23_2" function="internal">
        <lane id=":B23_2_0" index="0" speed="11.18" length="11.20" shape="254.00,1841.60 242.80,1841.60"/>
    </edge>
    <edge id=":B23_3" function="internal">
        <lane id=":B23_3_0" index="0" speed="6.51" length="4.11" shape="254.00,1841.60 251.55,1841.25 250.15,1840.41"/>
    </edge>
    <edge id=":B23_4" function="internal">
        <lane id=":B23_4_0" index="0" speed="6.51" length="4.93" shape="250.15,1840.41 249.80,1840.20 248.75,1838.45 248.40,1836.00"/>
    </edge>
    <edge id=":B24_0" function="internal">
        <lane id=":B24_0_0" index="0" speed="11.18" length="11.20" shape="248.40,1924.00 248.40,1912.80"/>
    </edge>
    <edge id=":B24_1" function="internal">
        <lane id=":B24_1_0" index="0" speed="6.51" length="4.11" shape="248.40,1924.00 248.75,1921.55 249.59,1920.15"/>
    </edge>
    <edge id=":B24_4" function="internal">
        <lane id=":B24_4_0" index="0" speed="6.51" length="4.93" shape="249.59,1920.15 249.80,1919.80 251.55,1918.75 254.00,1918.40"/>
    </edge>
    <edge id=":B24_2" function="internal">
        <lane id=":B24_2_0" index="0" speed="6.51" length="9.03" shape="242.80,1918.40 245.25,1918.05 247.00,1917.00 248.05,1915.25 248.40,1912.80"/>
    </edge>
    <edge id=":B24_3" function="internal">
        <lane id=":B24_3_0" index="0" speed="11.18" length="11.20" shape="242.80,1918.40 254.00,1918.40"/>
    </edge>
    <edge id=":B25_0" function="internal">
        <lane id=":B25_0_0" index="0" speed="6.51" length="9.03" shape="248.40,2007.20 248.05,2004.75 247.00,2003.00 245.25,2001.95 242.80,2001.60"/>
    </edge>
    <edge id=":B25_1" function="internal">
        <lane id=":B25_1_0" index="0" speed="11.18" length="11.20" shape="248.40,2007.20 248.40,1996.00"/>
    </edge>
    <edge id=":B25_2" function="internal">
        <lane id=":B25_2_0" index="0" speed="11.18" length="11.20" shape="254.00,2001.60 242.80,2001.60"/>
    </edge>
    <edge id=":B25_3" function="internal">
        <lane id=":B25_3_0" index="0" speed="6.51" length="4.11" shape="254.00,2001.60 251.55,2001.25 250.15,2000.41"/>
    </edge>
    <edge id=":B25_4" function="internal">
        <lane id=":B25_4_0" index="0" speed="6.51" length="4.93" shape="250.15,2000.41 249.80,2000.20 248.75,1998.45 248.40,1996.00"/>
    </edge>
    <edge id=":B26_0" function="internal">
        <lane id=":B26_0_0" index="0" speed="11.18" length="11.20" shape="248.40,2084.00 248.40,2072.80"/>
    </edge>
    <edge id=":B26_1" function="internal">
        <lane id=":B26_1_0" index="0" speed="6.51" length="4.11" shape="248.40,2084.00 248.75,2081.55 249.59,2080.15"/>
    </edge>
    <edge id=":B26_4" function="internal">
        <lane id=":B26_4_0" index="0" speed="6.51" length="4.93" shape="249.59,2080.15 249.80,2079.80 251.55,2078.75 254.00,2078.40"/>
    </edge>
    <edge id=":B26_2" function="internal">
        <lane id=":B26_2_0" index="0" speed="6.51" length="9.03" shape="242.80,2078.40 245.25,2078.05 247.00,2077.00 248.05,2075.25 248.40,2072.80"/>
    </edge>
    <edge id=":B26_3" function="internal">
        <lane id=":B26_3_0" index="0" speed="11.18" length="11.20" shape="242.80,2078.40 254.00,2078.40"/>
    </edge>
    <edge id=":B27_0" function="internal">
        <lane id=":B27_0_0" index="0" speed="6.51" length="9.03" shape="248.40,2167.20 248.05,2164.75 247.00,2163.00 245.25,2161.95 242.80,2161.60"/>
    </edge>
    <edge id=":B27_1" function="internal">
        <lane id=":B27_1_0" index="0" speed="11.18" length="11.20" shape="248.40,2167.20 248.40,2156.00"/>
    </edge>
    <edge id=":B27_2" function="internal">
        <lane id=":B27_2_0" index="0" speed="11.18" length="11.20" shape="254.00,2161.60 242.80,2161.60"/>
    </edge>
    <edge id=":B27_3" function="internal">
        <lane id=":B27_3_0" index="0" speed="6.51" length="4.11" shape="254.00,2161.60 251.55,2161.25 250.15,2160.41"/>
    </edge>
    <edge id=":B27_4" function="internal">
        <lane id=":B27_4_0" index="0" speed="6.51" length="4.93" shape="250.15,2160.41 249.80,2160.20 248.75,2158.45 248.40,2156.00"/>
    </edge>
    <edge id=":B28_0" function="internal">
        <lane id=":B28_0_0" index="0" speed="11.18" length="11.20" shape="248.40,2244.00 248.40,2232.80"/>
    </edge>
    <edge id=":B28_1" function="internal">
        <lane id=":B28_1_0" index="0" speed="6.51" length="4.11" shape="248.40,2244.00 248.75,2241.55 249.59,2240.15"/>
    </edge>
    <edge id=":B28_4" function="internal">
        <lane id=":B28_4_0" index="0" speed="6.51" length="4.93" shape="249.59,2240.15 249.80,2239.80 251.55,2238.75 254.00,2238.40"/>
    </edge>
    <edge id=":B28_2" function="internal">
        <lane id=":B28_2_0" index="0" speed="6.51" length="9.03" shape="242.80,2238.40 245.25,2238.05 247.00,2237.00 248.05,2235.25 248.40,2232.80"/>
    </edge>
    <edge id=":B28_3" function="internal">
        <lane id=":B28_3_0" index="0" speed="11.18" length="11.20" shape="242.80,2238.40 254.00,2238.40"/>
    </edge>
    <edge id=":B29_0" function="internal">
        <lane id=":B29_0_0" index="0" speed="6.51" length="9.03" shape="248.40,2327.20 248.05,2324.75 247.00,2323.00 245.25,2321.95 242.80,2321.60"/>
    </edge>
    <edge id=":B29_1" function="internal">
        <lane id=":B29_1_0" index="0" speed="11.18" length="11.20" shape="248.40,2327.20 248.40,2316.00"/>
    </edge>
    <edge id=":B29_2" function="internal">
        <lane id=":B29_2_0" index="0" speed="11.18" length="11.20" shape="254.00,2321.60 242.80,2321.60"/>
    </edge>
    <edge id=":B29_3" function="internal">
        <lane id=":B29_3_0" index="0" speed="6.51" length="4.11" shape="254.00,2321.60 251.55,2321.25 250.15,2320.41"/>
    </edge>
    <edge id=":B29_4" function="internal">
        <lane id=":B29_4_0" index="0" speed="6.51" length="4.93" shape="250.15,2320.41 249.80,2320.20 248.75,2318.45 248.40,2316.00"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="248.40,247.20 248.05,244.75 247.00,243.00 245.25,241.95 242.80,241.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="11.18" length="11.20" shape="248.40,247.20 248.40,236.00"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="11.18" length="11.20" shape="254.00,241.60 242.80,241.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="4.11" shape="254.00,241.60 251.55,241.25 250.15,240.41"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="4.93" shape="250.15,240.41 249.80,240.20 248.75,238.45 248.40,236.00"/>
    </edge>
    <edge id=":B30_0" function="internal">
        <lane id=":B30_0_0" index="0" speed="7.33" length="2.51" shape="254.00,2401.60 251.55,2401.05"/>
    </edge>
    <edge id=":B30_3" function="internal">
        <lane id=":B30_3_0" index="0" speed="7.33" length="9.21" shape="251.55,2401.05 249.80,2399.40 248.75,2396.65 248.40,2392.80"/>
    </edge>
    <edge id=":B30_1" function="internal">
        <lane id=":B30_1_0" index="0" speed="6.51" length="9.03" shape="242.80,2398.40 245.25,2398.05 247.00,2397.00 248.05,2395.25 248.40,2392.80"/>
    </edge>
    <edge id=":B30_2" function="internal">
        <lane id=":B30_2_0" index="0" speed="11.18" length="11.20" shape="242.80,2398.40 254.00,2398.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="11.18" length="11.20" shape="248.40,324.00 248.40,312.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="6.51" length="4.11" shape="248.40,324.00 248.75,321.55 249.59,320.15"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="4.93" shape="249.59,320.15 249.80,319.80 251.55,318.75 254.00,318.40"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="6.51" length="9.03" shape="242.80,318.40 245.25,318.05 247.00,317.00 248.05,315.25 248.40,312.80"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="11.18" length="11.20" shape="242.80,318.40 254.00,318.40"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="248.40,407.20 248.05,404.75 247.00,403.00 245.25,401.95 242.80,401.60"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="11.18" length="11.20" shape="248.40,407.20 248.40,396.00"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="11.18" length="11.20" shape="254.00,401.60 242.80,401.60"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.51" length="4.11" shape="254.00,401.60 251.55,401.25 250.15,400.41"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="6.51" length="4.93" shape="250.15,400.41 249.80,400.20 248.75,398.45 248.40,396.00"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="11.18" length="11.20" shape="248.40,484.00 248.40,472.80"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="6.51" length="4.11" shape="248.40,484.00 248.75,481.55 249.59,480.15"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="6.51" length="4.93" shape="249.59,480.15 249.80,479.80 251.55,478.75 254.00,478.40"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="6.51" length="9.03" shape="242.80,478.40 245.25,478.05 247.00,477.00 248.05,475.25 248.40,472.80"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="11.18" length="11.20" shape="242.80,478.40 254.00,478.40"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="6.51" length="9.03" shape="248.40,567.20 248.05,564.75 247.00,563.00 245.25,561.95 242.80,561.60"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="11.18" length="11.20" shape="248.40,567.20 248.40,556.00"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="11.18" length="11.20" shape="254.00,561.60 242.80,561.60"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="6.51" length="4.11" shape="254.00,561.60 251.55,561.25 250.15,560.41"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="6.51" length="4.93" shape="250.15,560.41 249.80,560.20 248.75,558.45 248.40,556.00"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="11.18" length="11.20" shape="248.40,644.00 248.40,632.80"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="6.51" length="4.11" shape="248.40,644.00 248.75,641.55 249.59,640.15"/>
    </edge>
    <edge id=":B8_4" function="internal">
        <lane id=":B8_4_0" index="0" speed="6.51" length="4.93" shape="249.59,640.15 249.80,639.80 251.55,638.75 254.00,638.40"/>
    </edge>
    <edge id=":B8_2" function="internal">
        <lane id=":B8_2_0" index="0" speed="6.51" length="9.03" shape="242.80,638.40 245.25,638.05 247.00,637.00 248.05,635.25 248.40,632.80"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="11.18" length="11.20" shape="242.80,638.40 254.00,638.40"/>
    </edge>
    <edge id=":B9_0" function="internal">
        <lane id=":B9_0_0" index="0" speed="6.51" length="9.03" shape="248.40,727.20 248.05,724.75 247.00,723.00 245.25,721.95 242.80,721.60"/>
    </edge>
    <edge id=":B9_1" function="internal">
        <lane id=":B9_1_0" index="0" speed="11.18" length="11.20" shape="248.40,727.20 248.40,716.00"/>
    </edge>
    <edge id=":B9_2" function="internal">
        <lane id=":B9_2_0" index="0" speed="11.18" length="11.20" shape="254.00,721.60 242.80,721.60"/>
    </edge>
    <edge id=":B9_3" function="internal">
        <lane id=":B9_3_0" index="0" speed="6.51" length="4.11" shape="254.00,721.60 251.55,721.25 250.15,720.41"/>
    </edge>
    <edge id=":B9_4" function="internal">
        <lane id=":B9_4_0" index="0" speed="6.51" length="4.93" shape="250.15,720.41 249.80,720.20 248.75,718.45 248.40,716.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1.60 504.75,1.95 503.00,3.00 501.95,4.75 501.60,7.20"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1.60 496.00,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="11.18" length="11.20" shape="496.00,-1.60 507.20,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="7.33" length="2.51" shape="496.00,-1.60 498.45,-1.05"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="7.33" length="9.21" shape="498.45,-1.05 500.20,0.60 501.25,3.35 501.60,7.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="507.20,81.60 504.75,81.95 503.00,83.00 501.95,84.75 501.60,87.20"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="11.18" length="11.20" shape="507.20,81.60 496.00,81.60"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="11.18" length="11.20" shape="501.60,76.00 501.60,87.20"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="4.11" shape="501.60,76.00 501.25,78.45 500.41,79.85"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="4.93" shape="500.41,79.85 500.20,80.20 498.45,81.25 496.00,81.60"/>
    </edge>
    <edge id=":C10_0" function="internal">
        <lane id=":C10_0_0" index="0" speed="6.51" length="9.03" shape="507.20,801.60 504.75,801.95 503.00,803.00 501.95,804.75 501.60,807.20"/>
    </edge>
    <edge id=":C10_1" function="internal">
        <lane id=":C10_1_0" index="0" speed="11.18" length="11.20" shape="507.20,801.60 496.00,801.60"/>
    </edge>
    <edge id=":C10_2" function="internal">
        <lane id=":C10_2_0" index="0" speed="6.51" length="9.03" shape="501.60,792.80 501.95,795.25 503.00,797.00 504.75,798.05 507.20,798.40"/>
    </edge>
    <edge id=":C10_3" function="internal">
        <lane id=":C10_3_0" index="0" speed="11.18" length="14.40" shape="501.60,792.80 501.60,807.20"/>
    </edge>
    <edge id=":C10_4" function="internal">
        <lane id=":C10_4_0" index="0" speed="7.33" length="11.73" shape="501.60,792.80 501.25,796.65 500.20,799.40 498.45,801.05 496.00,801.60"/>
    </edge>
    <edge id=":C10_5" function="internal">
        <lane id=":C10_5_0" index="0" speed="11.18" length="11.20" shape="496.00,798.40 507.20,798.40"/>
    </edge>
    <edge id=":C10_6" function="internal">
        <lane id=":C10_6_0" index="0" speed="7.33" length="2.51" shape="496.00,798.40 498.45,798.95"/>
    </edge>
    <edge id=":C10_7" function="internal">
        <lane id=":C10_7_0" index="0" speed="7.33" length="9.21" shape="498.45,798.95 500.20,800.60 501.25,803.35 501.60,807.20"/>
    </edge>
    <edge id=":C11_0" function="internal">
        <lane id=":C11_0_0" index="0" speed="6.51" length="9.03" shape="507.20,881.60 504.75,881.95 503.00,883.00 501.95,884.75 501.60,887.20"/>
    </edge>
    <edge id=":C11_1" function="internal">
        <lane id=":C11_1_0" index="0" speed="11.18" length="11.20" shape="507.20,881.60 496.00,881.60"/>
    </edge>
    <edge id=":C11_2" function="internal">
        <lane id=":C11_2_0" index="0" speed="11.18" length="11.20" shape="501.60,876.00 501.60,887.20"/>
    </edge>
    <edge id=":C11_3" function="internal">
        <lane id=":C11_3_0" index="0" speed="6.51" length="4.11" shape="501.60,876.00 501.25,878.45 500.41,879.85"/>
    </edge>
    <edge id=":C11_4" function="internal">
        <lane id=":C11_4_0" index="0" speed="6.51" length="4.93" shape="500.41,879.85 500.20,880.20 498.45,881.25 496.00,881.60"/>
    </edge>
    <edge id=":C12_0" function="internal">
        <lane id=":C12_0_0" index="0" speed="6.51" length="9.03" shape="501.60,952.80 501.95,955.25 503.00,957.00 504.75,958.05 507.20,958.40"/>
    </edge>
    <edge id=":C12_1" function="internal">
        <lane id=":C12_1_0" index="0" speed="11.18" length="11.20" shape="501.60,952.80 501.60,964.00"/>
    </edge>
    <edge id=":C12_2" function="internal">
        <lane id=":C12_2_0" index="0" speed="11.18" length="11.20" shape="496.00,958.40 507.20,958.40"/>
    </edge>
    <edge id=":C12_3" function="internal">
        <lane id=":C12_3_0" index="0" speed="6.51" length="4.11" shape="496.00,958.40 498.45,958.75 499.85,959.59"/>
    </edge>
    <edge id=":C12_4" function="internal">
        <lane id=":C12_4_0" index="0" speed="6.51" length="4.93" shape="499.85,959.59 500.20,959.80 501.25,961.55 501.60,964.00"/>
    </edge>
    <edge id=":C13_0" function="internal">
        <lane id=":C13_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1041.60 504.75,1041.95 503.00,1043.00 501.95,1044.75 501.60,1047.20"/>
    </edge>
    <edge id=":C13_1" function="internal">
        <lane id=":C13_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1041.60 496.00,1041.60"/>
    </edge>
    <edge id=":C13_2" function="internal">
        <lane id=":C13_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1036.00 501.60,1047.20"/>
    </edge>
    <edge id=":C13_3" function="internal">
        <lane id=":C13_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1036.00 501.25,1038.45 500.41,1039.85"/>
    </edge>
    <edge id=":C13_4" function="internal">
        <lane id=":C13_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1039.85 500.20,1040.20 498.45,1041.25 496.00,1041.60"/>
    </edge>
    <edge id=":C14_0" function="internal">
        <lane id=":C14_0_0" index="0" speed="6.51" length="9.03" shape="501.60,1112.80 501.95,1115.25 503.00,1117.00 504.75,1118.05 507.20,1118.40"/>
    </edge>
    <edge id=":C14_1" function="internal">
        <lane id=":C14_1_0" index="0" speed="11.18" length="11.20" shape="501.60,1112.80 501.60,1124.00"/>
    </edge>
    <edge id=":C14_2" function="internal">
        <lane id=":C14_2_0" index="0" speed="11.18" length="11.20" shape="496.00,1118.40 507.20,1118.40"/>
    </edge>
    <edge id=":C14_3" function="internal">
        <lane id=":C14_3_0" index="0" speed="6.51" length="4.11" shape="496.00,1118.40 498.45,1118.75 499.85,1119.59"/>
    </edge>
    <edge id=":C14_4" function="internal">
        <lane id=":C14_4_0" index="0" speed="6.51" length="4.93" shape="499.85,1119.59 500.20,1119.80 501.25,1121.55 501.60,1124.00"/>
    </edge>
    <edge id=":C15_0" function="internal">
        <lane id=":C15_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1201.60 504.75,1201.95 503.00,1203.00 501.95,1204.75 501.60,1207.20"/>
    </edge>
    <edge id=":C15_1" function="internal">
        <lane id=":C15_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1201.60 496.00,1201.60"/>
    </edge>
    <edge id=":C15_2" function="internal">
        <lane id=":C15_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1196.00 501.60,1207.20"/>
    </edge>
    <edge id=":C15_3" function="internal">
        <lane id=":C15_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1196.00 501.25,1198.45 500.41,1199.85"/>
    </edge>
    <edge id=":C15_4" function="internal">
        <lane id=":C15_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1199.85 500.20,1200.20 498.45,1201.25 496.00,1201.60"/>
    </edge>
    <edge id=":C16_0" function="internal">
        <lane id=":C16_0_0" index="0" speed="6.51" length="9.03" shape="501.60,1272.80 501.95,1275.25 503.00,1277.00 504.75,1278.05 507.20,1278.40"/>
    </edge>
    <edge id=":C16_1" function="internal">
        <lane id=":C16_1_0" index="0" speed="11.18" length="11.20" shape="501.60,1272.80 501.60,1284.00"/>
    </edge>
    <edge id=":C16_2" function="internal">
        <lane id=":C16_2_0" index="0" speed="11.18" length="11.20" shape="496.00,1278.40 507.20,1278.40"/>
    </edge>
    <edge id=":C16_3" function="internal">
        <lane id=":C16_3_0" index="0" speed="6.51" length="4.11" shape="496.00,1278.40 498.45,1278.75 499.85,1279.59"/>
    </edge>
    <edge id=":C16_4" function="internal">
        <lane id=":C16_4_0" index="0" speed="6.51" length="4.93" shape="499.85,1279.59 500.20,1279.80 501.25,1281.55 501.60,1284.00"/>
    </edge>
    <edge id=":C17_0" function="internal">
        <lane id=":C17_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1361.60 504.75,1361.95 503.00,1363.00 501.95,1364.75 501.60,1367.20"/>
    </edge>
    <edge id=":C17_1" function="internal">
        <lane id=":C17_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1361.60 496.00,1361.60"/>
    </edge>
    <edge id=":C17_2" function="internal">
        <lane id=":C17_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1356.00 501.60,1367.20"/>
    </edge>
    <edge id=":C17_3" function="internal">
        <lane id=":C17_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1356.00 501.25,1358.45 500.41,1359.85"/>
    </edge>
    <edge id=":C17_4" function="internal">
        <lane id=":C17_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1359.85 500.20,1360.20 498.45,1361.25 496.00,1361.60"/>
    </edge>
    <edge id=":C18_0" function="internal">
        <lane id=":C18_0_0" index="0" speed="6.51" length="9.03" shape="501.60,1432.80 501.95,1435.25 503.00,1437.00 504.75,1438.05 507.20,1438.40"/>
    </edge>
    <edge id=":C18_1" function="internal">
        <lane id=":C18_1_0" index="0" speed="11.18" length="11.20" shape="501.60,1432.80 501.60,1444.00"/>
    </edge>
    <edge id=":C18_2" function="internal">
        <lane id=":C18_2_0" index="0" speed="11.18" length="11.20" shape="496.00,1438.40 507.20,1438.40"/>
    </edge>
    <edge id=":C18_3" function="internal">
        <lane id=":C18_3_0" index="0" speed="6.51" length="4.11" shape="496.00,1438.40 498.45,1438.75 499.85,1439.59"/>
    </edge>
    <edge id=":C18_4" function="internal">
        <lane id=":C18_4_0" index="0" speed="6.51" length="4.93" shape="499.85,1439.59 500.20,1439.80 501.25,1441.55 501.60,1444.00"/>
    </edge>
    <edge id=":C19_0" function="internal">
        <lane id=":C19_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1521.60 504.75,1521.95 503.00,1523.00 501.95,1524.75 501.60,1527.20"/>
    </edge>
    <edge id=":C19_1" function="internal">
        <lane id=":C19_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1521.60 496.00,1521.60"/>
    </edge>
    <edge id=":C19_2" function="internal">
        <lane id=":C19_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1516.00 501.60,1527.20"/>
    </edge>
    <edge id=":C19_3" function="internal">
        <lane id=":C19_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1516.00 501.25,1518.45 500.41,1519.85"/>
    </edge>
    <edge id=":C19_4" function="internal">
        <lane id=":C19_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1519.85 500.20,1520.20 498.45,1521.25 496.00,1521.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="501.60,152.80 501.95,155.25 503.00,157.00 504.75,158.05 507.20,158.40"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="11.18" length="11.20" shape="501.60,152.80 501.60,164.00"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="11.18" length="11.20" shape="496.00,158.40 507.20,158.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="4.11" shape="496.00,158.40 498.45,158.75 499.85,159.59"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="4.93" shape="499.85,159.59 500.20,159.80 501.25,161.55 501.60,164.00"/>
    </edge>
    <edge id=":C20_0" function="internal">
        <lane id=":C20_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1601.60 504.75,1601.95 503.00,1603.00 501.95,1604.75 501.60,1607.20"/>
    </edge>
    <edge id=":C20_1" function="internal">
        <lane id=":C20_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1601.60 496.00,1601.60"/>
    </edge>
    <edge id=":C20_2" function="internal">
        <lane id=":C20_2_0" index="0" speed="6.51" length="9.03" shape="501.60,1592.80 501.95,1595.25 503.00,1597.00 504.75,1598.05 507.20,1598.40"/>
    </edge>
    <edge id=":C20_3" function="internal">
        <lane id=":C20_3_0" index="0" speed="11.18" length="14.40" shape="501.60,1592.80 501.60,1607.20"/>
    </edge>
    <edge id=":C20_4" function="internal">
        <lane id=":C20_4_0" index="0" speed="7.33" length="11.73" shape="501.60,1592.80 501.25,1596.65 500.20,1599.40 498.45,1601.05 496.00,1601.60"/>
    </edge>
    <edge id=":C20_5" function="internal">
        <lane id=":C20_5_0" index="0" speed="11.18" length="11.20" shape="496.00,1598.40 507.20,1598.40"/>
    </edge>
    <edge id=":C20_6" function="internal">
        <lane id=":C20_6_0" index="0" speed="7.33" length="2.51" shape="496.00,1598.40 498.45,1598.95"/>
    </edge>
    <edge id=":C20_7" function="internal">
        <lane id=":C20_7_0" index="0" speed="7.33" length="9.21" shape="498.45,1598.95 500.20,1600.60 501.25,1603.35 501.60,1607.20"/>
    </edge>
    <edge id=":C21_0" function="internal">
        <lane id=":C21_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1681.60 504.75,1681.95 503.00,1683.00 501.95,1684.75 501.60,1687.20"/>
    </edge>
    <edge id=":C21_1" function="internal">
        <lane id=":C21_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1681.60 496.00,1681.60"/>
    </edge>
    <edge id=":C21_2" function="internal">
        <lane id=":C21_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1676.00 501.60,1687.20"/>
    </edge>
    <edge id=":C21_3" function="internal">
        <lane id=":C21_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1676.00 501.25,1678.45 500.41,1679.85"/>
    </edge>
    <edge id=":C21_4" function="internal">
        <lane id=":C21_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1679.85 500.20,1680.20 498.45,1681.25 496.00,1681.60"/>
    </edge>
    <edge id=":C22_0" function="internal">
        <lane id=":C22_0_0" index="0" speed="6.51" length="9.03" shape="501.60,1752.80 501.95,1755.25 503.00,1757.00 504.75,1758.05 507.20,1758.40"/>
    </edge>
    <edge id=":C22_1" function="internal">
        <lane id=":C22_1_0" index="0" speed="11.18" length="11.20" shape="501.60,1752.80 501.60,1764.00"/>
    </edge>
    <edge id=":C22_2" function="internal">
        <lane id=":C22_2_0" index="0" speed="11.18" length="11.20" shape="496.00,1758.40 507.20,1758.40"/>
    </edge>
    <edge id=":C22_3" function="internal">
        <lane id=":C22_3_0" index="0" speed="6.51" length="4.11" shape="496.00,1758.40 498.45,1758.75 499.85,1759.59"/>
    </edge>
    <edge id=":C22_4" function="internal">
        <lane id=":C22_4_0" index="0" speed="6.51" length="4.93" shape="499.85,1759.59 500.20,1759.80 501.25,1761.55 501.60,1764.00"/>
    </edge>
    <edge id=":C23_0" function="internal">
        <lane id=":C23_0_0" index="0" speed="6.51" length="9.03" shape="507.20,1841.60 504.75,1841.95 503.00,1843.00 501.95,1844.75 501.60,1847.20"/>
    </edge>
    <edge id=":C23_1" function="internal">
        <lane id=":C23_1_0" index="0" speed="11.18" length="11.20" shape="507.20,1841.60 496.00,1841.60"/>
    </edge>
    <edge id=":C23_2" function="internal">
        <lane id=":C23_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1836.00 501.60,1847.20"/>
    </edge>
    <edge id=":C23_3" function="internal">
        <lane id=":C23_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1836.00 501.25,1838.45 500.41,1839.85"/>
    </edge>
    <edge id=":C23_4" function="internal">
        <lane id=":C23_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1839.85 500.20,1840.20 498.45,1841.25 496.00,1841.60"/>
    </edge>
    <edge id=":C24_0" function="internal">
        <lane id=":C24_0_0" index="0" speed="6.51" length="9.03" shape="501.60,1912.80 501.95,1915.25 503.00,1917.00 504.75,1918.05 507.20,1918.40"/>
    </edge>
    <edge id=":C24_1" function="internal">
        <lane id=":C24_1_0" index="0" speed="11.18" length="11.20" shape="501.60,1912.80 501.60,1924.00"/>
    </edge>
    <edge id=":C24_2" function="internal">
        <lane id=":C24_2_0" index="0" speed="11.18" length="11.20" shape="496.00,1918.40 507.20,1918.40"/>
    </edge>
    <edge id=":C24_3" function="internal">
        <lane id=":C24_3_0" index="0" speed="6.51" length="4.11" shape="496.00,1918.40 498.45,1918.75 499.85,1919.59"/>
    </edge>
    <edge id=":C24_4" function="internal">
        <lane id=":C24_4_0" index="0" speed="6.51" length="4.93" shape="499.85,1919.59 500.20,1919.80 501.25,1921.55 501.60,1924.00"/>
    </edge>
    <edge id=":C25_0" function="internal">
        <lane id=":C25_0_0" index="0" speed="6.51" length="9.03" shape="507.20,2001.60 504.75,2001.95 503.00,2003.00 501.95,2004.75 501.60,2007.20"/>
    </edge>
    <edge id=":C25_1" function="internal">
        <lane id=":C25_1_0" index="0" speed="11.18" length="11.20" shape="507.20,2001.60 496.00,2001.60"/>
    </edge>
    <edge id=":C25_2" function="internal">
        <lane id=":C25_2_0" index="0" speed="11.18" length="11.20" shape="501.60,1996.00 501.60,2007.20"/>
    </edge>
    <edge id=":C25_3" function="internal">
        <lane id=":C25_3_0" index="0" speed="6.51" length="4.11" shape="501.60,1996.00 501.25,1998.45 500.41,1999.85"/>
    </edge>
    <edge id=":C25_4" function="internal">
        <lane id=":C25_4_0" index="0" speed="6.51" length="4.93" shape="500.41,1999.85 500.20,2000.20 498.45,2001.25 496.00,2001.60"/>
    </edge>
    <edge id=":C26_0" function="internal">
        <lane id=":C26_0_0" index="0" speed="6.51" length="9.03" shape="501.60,2072.80 501.95,2075.25 503.00,2077.00 504.75,2078.05 507.20,2078.40"/>
    </edge>
    <edge id=":C26_1" function="internal">
        <lane id=":C26_1_0" index="0" speed="11.18" length="11.20" shape="501.60,2072.80 501.60,2084.00"/>
    </edge>
    <edge id=":C26_2" function="internal">
        <lane id=":C26_2_0" index="0" speed="11.18" length="11.20" shape="496.00,2078.40 507.20,2078.40"/>
    </edge>
    <edge id=":C26_3" function="internal">
        <lane id=":C26_3_0" index="0" speed="6.51" length="4.11" shape="496.00,2078.40 498.45,2078.75 499.85,2079.59"/>
    </edge>
    <edge id=":C26_4" function="internal">
        <lane id=":C26_4_0" index="0" speed="6.51" length="4.93" shape="499.85,2079.59 500.20,2079.80 501.25,2081.55 501.60,2084.00"/>
    </edge>
    <edge id=":C27_0" function="internal">
        <lane id=":C27_0_0" index="0" speed="6.51" length="9.03" shape="507.20,2161.60 504.75,2161.95 503.00,2163.00 501.95,2164.75 501.60,2167.20"/>
    </edge>
    <edge id=":C27_1" function="internal">
        <lane id=":C27_1_0" index="0" speed="11.18" length="11.20" shape="507.20,2161.60 496.00,2161.60"/>
    </edge>
    <edge id=":C27_2" function="internal">
        <lane id=":C27_2_0" index="0" speed="11.18" length="11.20" shape="501.60,2156.00 501.60,2167.20"/>
    </edge>
    <edge id=":C27_3" function="internal">
        <lane id=":C27_3_0" index="0" speed="6.51" length="4.11" shape="501.60,2156.00 501.25,2158.45 500.41,2159.85"/>
    </edge>
    <edge id=":C27_4" function="internal">
        <lane id=":C27_4_0" index="0" speed="6.51" length="4.93" shape="500.41,2159.85 500.20,2160.20 498.45,2161.25 496.00,2161.60"/>
    </edge>
    <edge id=":C28_0" function="internal">
        <lane id=":C28_0_0" index="0" speed="6.51" length="9.03" shape="501.60,2232.80 501.95,2235.25 503.00,2237.00 504.75,2238.05 507.20,2238.40"/>
    </edge>
    <edge id=":C28_1" function="internal">
        <lane id=":C28_1_0" index="0" speed="11.18" length="11.20" shape="501.60,2232.80 501.60,2244.00"/>
    </edge>
    <edge id=":C28_2" function="internal">
        <lane id=":C28_2_0" index="0" speed="11.18" length="11.20" shape="496.00,2238.40 507.20,2238.40"/>
    </edge>
    <edge id=":C28_3" function="internal">
        <lane id=":C28_3_0" index="0" speed="6.51" length="4.11" shape="496.00,2238.40 498.45,2238.75 499.85,2239.59"/>
    </edge>
    <edge id=":C28_4" function="internal">
        <lane id=":C28_4_0" index="0" speed="6.51" length="4.93" shape="499.85,2239.59 500.20,2239.80 501.25,2241.55 501.60,2244.00"/>
    </edge>
    <edge id=":C29_0" function="internal">
        <lane id=":C29_0_0" index="0" speed="6.51" length="9.03" shape="507.20,2321.60 504.75,2321.95 503.00,2323.00 501.95,2324.75 501.60,2327.20"/>
    </edge>
    <edge id=":C29_1" function="internal">
        <lane id=":C29_1_0" index="0" speed="11.18" length="11.20" shape="507.20,2321.60 496.00,2321.60"/>
    </edge>
    <edge id=":C29_2" function="internal">
        <lane id=":C29_2_0" index="0" speed="11.18" length="11.20" shape="501.60,2316.00 501.60,2327.20"/>
    </edge>
    <edge id=":C29_3" function="internal">
        <lane id=":C29_3_0" index="0" speed="6.51" length="4.11" shape="501.60,2316.00 501.25,2318.45 500.41,2319.85"/>
    </edge>
    <edge id=":C29_4" function="internal">
        <lane id=":C29_4_0" index="0" speed="6.51" length="4.93" shape="500.41,2319.85 500.20,2320.20 498.45,2321.25 496.00,2321.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="507.20,241.60 504.75,241.95 503.00,243.00 501.95,244.75 501.60,247.20"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="11.18" length="11.20" shape="507.20,241.60 496.00,241.60"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="11.18" length="11.20" shape="501.60,236.00 501.60,247.20"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="4.11" shape="501.60,236.00 501.25,238.45 500.41,239.85"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="4.93" shape="500.41,239.85 500.20,240.20 498.45,241.25 496.00,241.60"/>
    </edge>
    <edge id=":C30_0" function="internal">
        <lane id=":C30_0_0" index="0" speed="11.18" length="11.20" shape="507.20,2401.60 496.00,2401.60"/>
    </edge>
    <edge id=":C30_1" function="internal">
        <lane id=":C30_1_0" index="0" speed="6.51" length="9.03" shape="501.60,2392.80 501.95,2395.25 503.00,2397.00 504.75,2398.05 507.20,2398.40"/>
    </edge>
    <edge id=":C30_2" function="internal">
        <lane id=":C30_2_0" index="0" speed="7.33" length="11.73" shape="501.60,2392.80 501.25,2396.65 500.20,2399.40 498.45,2401.05 496.00,2401.60"/>
    </edge>
    <edge id=":C30_3" function="internal">
        <lane id=":C30_3_0" index="0" speed="11.18" length="11.20" shape="496.00,2398.40 507.20,2398.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="501.60,312.80 501.95,315.25 503.00,317.00 504.75,318.05 507.20,318.40"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="11.18" length="11.20" shape="501.60,312.80 501.60,324.00"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="11.18" length="11.20" shape="496.00,318.40 507.20,318.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="4.11" shape="496.00,318.40 498.45,318.75 499.85,319.59"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="4.93" shape="499.85,319.59 500.20,319.80 501.25,321.55 501.60,324.00"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="507.20,401.60 504.75,401.95 503.00,403.00 501.95,404.75 501.60,407.20"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="11.18" length="11.20" shape="507.20,401.60 496.00,401.60"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="11.18" length="11.20" shape="501.60,396.00 501.60,407.20"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="6.51" length="4.11" shape="501.60,396.00 501.25,398.45 500.41,399.85"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="6.51" length="4.93" shape="500.41,399.85 500.20,400.20 498.45,401.25 496.00,401.60"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" shape="501.60,472.80 501.95,475.25 503.00,477.00 504.75,478.05 507.20,478.40"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="11.18" length="11.20" shape="501.60,472.80 501.60,484.00"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="11.18" length="11.20" shape="496.00,478.40 507.20,478.40"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="6.51" length="4.11" shape="496.00,478.40 498.45,478.75 499.85,479.59"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="6.51" length="4.93" shape="499.85,479.59 500.20,479.80 501.25,481.55 501.60,484.00"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="6.51" length="9.03" shape="507.20,561.60 504.75,561.95 503.00,563.00 501.95,564.75 501.60,567.20"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="11.18" length="11.20" shape="507.20,561.60 496.00,561.60"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="11.18" length="11.20" shape="501.60,556.00 501.60,567.20"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="6.51" length="4.11" shape="501.60,556.00 501.25,558.45 500.41,559.85"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="6.51" length="4.93" shape="500.41,559.85 500.20,560.20 498.45,561.25 496.00,561.60"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="6.51" length="9.03" shape="501.60,632.80 501.95,635.25 503.00,637.00 504.75,638.05 507.20,638.40"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="11.18" length="11.20" shape="501.60,632.80 501.60,644.00"/>
    </edge>
    <edge id=":C8_2" function="internal">
        <lane id=":C8_2_0" index="0" speed="11.18" length="11.20" shape="496.00,638.40 507.20,638.40"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="6.51" length="4.11" shape="496.00,638.40 498.45,638.75 499.85,639.59"/>
    </edge>
    <edge id=":C8_4" function="internal">
        <lane id=":C8_4_0" index="0" speed="6.51" length="4.93" shape="499.85,639.59 500.20,639.80 501.25,641.55 501.60,644.00"/>
    </edge>
    <edge id=":C9_0" function="internal">
        <lane id=":C9_0_0" index="0" speed="6.51" length="9.03" shape="507.20,721.60 504.75,721.95 503.00,723.00 501.95,724.75 501.60,727.20"/>
    </edge>
    <edge id=":C9_1" function="internal">
        <lane id=":C9_1_0" index="0" speed="11.18" length="11.20" shape="507.20,721.60 496.00,721.60"/>
    </edge>
    <edge id=":C9_2" function="internal">
        <lane id=":C9_2_0" index="0" speed="11.18" length="11.20" shape="501.60,716.00 501.60,727.20"/>
    </edge>
    <edge id=":C9_3" function="internal">
        <lane id=":C9_3_0" index="0" speed="6.51" length="4.11" shape="501.60,716.00 501.25,718.45 500.41,719.85"/>
    </edge>
    <edge id=":C9_4" function="internal">
        <lane id=":C9_4_0" index="0" speed="6.51" length="4.93" shape="500.41,719.85 500.20,720.20 498.45,721.25 496.00,721.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="748.40,7.20 748.05,4.75 747.00,3.00 745.25,1.95 742.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="7.33" length="11.73" shape="748.40,7.20 748.75,3.35 749.80,0.60 751.55,-1.05 754.00,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1.60 742.80,1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="11.18" length="11.20" shape="742.80,-1.60 754.00,-1.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="748.40,87.20 748.05,84.75 747.00,83.00 745.25,81.95 742.80,81.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="11.18" length="11.20" shape="748.40,87.20 748.40,76.00"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="11.18" length="11.20" shape="754.00,81.60 742.80,81.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="4.11" shape="754.00,81.60 751.55,81.25 750.15,80.41"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="4.93" shape="750.15,80.41 749.80,80.20 748.75,78.45 748.40,76.00"/>
    </edge>
    <edge id=":D10_0" function="internal">
        <lane id=":D10_0_0" index="0" speed="6.51" length="9.03" shape="748.40,807.20 748.05,804.75 747.00,803.00 745.25,801.95 742.80,801.60"/>
    </edge>
    <edge id=":D10_1" function="internal">
        <lane id=":D10_1_0" index="0" speed="11.18" length="14.40" shape="748.40,807.20 748.40,792.80"/>
    </edge>
    <edge id=":D10_2" function="internal">
        <lane id=":D10_2_0" index="0" speed="7.33" length="11.73" shape="748.40,807.20 748.75,803.35 749.80,800.60 751.55,798.95 754.00,798.40"/>
    </edge>
    <edge id=":D10_3" function="internal">
        <lane id=":D10_3_0" index="0" speed="11.18" length="11.20" shape="754.00,801.60 742.80,801.60"/>
    </edge>
    <edge id=":D10_4" function="internal">
        <lane id=":D10_4_0" index="0" speed="7.33" length="2.51" shape="754.00,801.60 751.55,801.05"/>
    </edge>
    <edge id=":D10_7" function="internal">
        <lane id=":D10_7_0" index="0" speed="7.33" length="9.21" shape="751.55,801.05 749.80,799.40 748.75,796.65 748.40,792.80"/>
    </edge>
    <edge id=":D10_5" function="internal">
        <lane id=":D10_5_0" index="0" speed="6.51" length="9.03" shape="742.80,798.40 745.25,798.05 747.00,797.00 748.05,795.25 748.40,792.80"/>
    </edge>
    <edge id=":D10_6" function="internal">
        <lane id=":D10_6_0" index="0" speed="11.18" length="11.20" shape="742.80,798.40 754.00,798.40"/>
    </edge>
    <edge id=":D11_0" function="internal">
        <lane id=":D11_0_0" index="0" speed="6.51" length="9.03" shape="748.40,887.20 748.05,884.75 747.00,883.00 745.25,881.95 742.80,881.60"/>
    </edge>
    <edge id=":D11_1" function="internal">
        <lane id=":D11_1_0" index="0" speed="11.18" length="11.20" shape="748.40,887.20 748.40,876.00"/>
    </edge>
    <edge id=":D11_2" function="internal">
        <lane id=":D11_2_0" index="0" speed="11.18" length="11.20" shape="754.00,881.60 742.80,881.60"/>
    </edge>
    <edge id=":D11_3" function="internal">
        <lane id=":D11_3_0" index="0" speed="6.51" length="4.11" shape="754.00,881.60 751.55,881.25 750.15,880.41"/>
    </edge>
    <edge id=":D11_4" function="internal">
        <lane id=":D11_4_0" index="0" speed="6.51" length="4.93" shape="750.15,880.41 749.80,880.20 748.75,878.45 748.40,876.00"/>
    </edge>
    <edge id=":D12_0" function="internal">
        <lane id=":D12_0_0" index="0" speed="11.18" length="11.20" shape="748.40,964.00 748.40,952.80"/>
    </edge>
    <edge id=":D12_1" function="internal">
        <lane id=":D12_1_0" index="0" speed="6.51" length="4.11" shape="748.40,964.00 748.75,961.55 749.59,960.15"/>
    </edge>
    <edge id=":D12_4" function="internal">
        <lane id=":D12_4_0" index="0" speed="6.51" length="4.93" shape="749.59,960.15 749.80,959.80 751.55,958.75 754.00,958.40"/>
    </edge>
    <edge id=":D12_2" function="internal">
        <lane id=":D12_2_0" index="0" speed="6.51" length="9.03" shape="742.80,958.40 745.25,958.05 747.00,957.00 748.05,955.25 748.40,952.80"/>
    </edge>
    <edge id=":D12_3" function="internal">
        <lane id=":D12_3_0" index="0" speed="11.18" length="11.20" shape="742.80,958.40 754.00,958.40"/>
    </edge>
    <edge id=":D13_0" function="internal">
        <lane id=":D13_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1047.20 748.05,1044.75 747.00,1043.00 745.25,1041.95 742.80,1041.60"/>
    </edge>
    <edge id=":D13_1" function="internal">
        <lane id=":D13_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1047.20 748.40,1036.00"/>
    </edge>
    <edge id=":D13_2" function="internal">
        <lane id=":D13_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1041.60 742.80,1041.60"/>
    </edge>
    <edge id=":D13_3" function="internal">
        <lane id=":D13_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1041.60 751.55,1041.25 750.15,1040.41"/>
    </edge>
    <edge id=":D13_4" function="internal">
        <lane id=":D13_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1040.41 749.80,1040.20 748.75,1038.45 748.40,1036.00"/>
    </edge>
    <edge id=":D14_0" function="internal">
        <lane id=":D14_0_0" index="0" speed="11.18" length="11.20" shape="748.40,1124.00 748.40,1112.80"/>
    </edge>
    <edge id=":D14_1" function="internal">
        <lane id=":D14_1_0" index="0" speed="6.51" length="4.11" shape="748.40,1124.00 748.75,1121.55 749.59,1120.15"/>
    </edge>
    <edge id=":D14_4" function="internal">
        <lane id=":D14_4_0" index="0" speed="6.51" length="4.93" shape="749.59,1120.15 749.80,1119.80 751.55,1118.75 754.00,1118.40"/>
    </edge>
    <edge id=":D14_2" function="internal">
        <lane id=":D14_2_0" index="0" speed="6.51" length="9.03" shape="742.80,1118.40 745.25,1118.05 747.00,1117.00 748.05,1115.25 748.40,1112.80"/>
    </edge>
    <edge id=":D14_3" function="internal">
        <lane id=":D14_3_0" index="0" speed="11.18" length="11.20" shape="742.80,1118.40 754.00,1118.40"/>
    </edge>
    <edge id=":D15_0" function="internal">
        <lane id=":D15_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1207.20 748.05,1204.75 747.00,1203.00 745.25,1201.95 742.80,1201.60"/>
    </edge>
    <edge id=":D15_1" function="internal">
        <lane id=":D15_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1207.20 748.40,1196.00"/>
    </edge>
    <edge id=":D15_2" function="internal">
        <lane id=":D15_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1201.60 742.80,1201.60"/>
    </edge>
    <edge id=":D15_3" function="internal">
        <lane id=":D15_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1201.60 751.55,1201.25 750.15,1200.41"/>
    </edge>
    <edge id=":D15_4" function="internal">
        <lane id=":D15_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1200.41 749.80,1200.20 748.75,1198.45 748.40,1196.00"/>
    </edge>
    <edge id=":D16_0" function="internal">
        <lane id=":D16_0_0" index="0" speed="11.18" length="11.20" shape="748.40,1284.00 748.40,1272.80"/>
    </edge>
    <edge id=":D16_1" function="internal">
        <lane id=":D16_1_0" index="0" speed="6.51" length="4.11" shape="748.40,1284.00 748.75,1281.55 749.59,1280.15"/>
    </edge>
    <edge id=":D16_4" function="internal">
        <lane id=":D16_4_0" index="0" speed="6.51" length="4.93" shape="749.59,1280.15 749.80,1279.80 751.55,1278.75 754.00,1278.40"/>
    </edge>
    <edge id=":D16_2" function="internal">
        <lane id=":D16_2_0" index="0" speed="6.51" length="9.03" shape="742.80,1278.40 745.25,1278.05 747.00,1277.00 748.05,1275.25 748.40,1272.80"/>
    </edge>
    <edge id=":D16_3" function="internal">
        <lane id=":D16_3_0" index="0" speed="11.18" length="11.20" shape="742.80,1278.40 754.00,1278.40"/>
    </edge>
    <edge id=":D17_0" function="internal">
        <lane id=":D17_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1367.20 748.05,1364.75 747.00,1363.00 745.25,1361.95 742.80,1361.60"/>
    </edge>
    <edge id=":D17_1" function="internal">
        <lane id=":D17_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1367.20 748.40,1356.00"/>
    </edge>
    <edge id=":D17_2" function="internal">
        <lane id=":D17_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1361.60 742.80,1361.60"/>
    </edge>
    <edge id=":D17_3" function="internal">
        <lane id=":D17_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1361.60 751.55,1361.25 750.15,1360.41"/>
    </edge>
    <edge id=":D17_4" function="internal">
        <lane id=":D17_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1360.41 749.80,1360.20 748.75,1358.45 748.40,1356.00"/>
    </edge>
    <edge id=":D18_0" function="internal">
        <lane id=":D18_0_0" index="0" speed="11.18" length="11.20" shape="748.40,1444.00 748.40,1432.80"/>
    </edge>
    <edge id=":D18_1" function="internal">
        <lane id=":D18_1_0" index="0" speed="6.51" length="4.11" shape="748.40,1444.00 748.75,1441.55 749.59,1440.15"/>
    </edge>
    <edge id=":D18_4" function="internal">
        <lane id=":D18_4_0" index="0" speed="6.51" length="4.93" shape="749.59,1440.15 749.80,1439.80 751.55,1438.75 754.00,1438.40"/>
    </edge>
    <edge id=":D18_2" function="internal">
        <lane id=":D18_2_0" index="0" speed="6.51" length="9.03" shape="742.80,1438.40 745.25,1438.05 747.00,1437.00 748.05,1435.25 748.40,1432.80"/>
    </edge>
    <edge id=":D18_3" function="internal">
        <lane id=":D18_3_0" index="0" speed="11.18" length="11.20" shape="742.80,1438.40 754.00,1438.40"/>
    </edge>
    <edge id=":D19_0" function="internal">
        <lane id=":D19_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1527.20 748.05,1524.75 747.00,1523.00 745.25,1521.95 742.80,1521.60"/>
    </edge>
    <edge id=":D19_1" function="internal">
        <lane id=":D19_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1527.20 748.40,1516.00"/>
    </edge>
    <edge id=":D19_2" function="internal">
        <lane id=":D19_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1521.60 742.80,1521.60"/>
    </edge>
    <edge id=":D19_3" function="internal">
        <lane id=":D19_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1521.60 751.55,1521.25 750.15,1520.41"/>
    </edge>
    <edge id=":D19_4" function="internal">
        <lane id=":D19_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1520.41 749.80,1520.20 748.75,1518.45 748.40,1516.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="11.18" length="11.20" shape="748.40,164.00 748.40,152.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="6.51" length="4.11" shape="748.40,164.00 748.75,161.55 749.59,160.15"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="4.93" shape="749.59,160.15 749.80,159.80 751.55,158.75 754.00,158.40"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="6.51" length="9.03" shape="742.80,158.40 745.25,158.05 747.00,157.00 748.05,155.25 748.40,152.80"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="11.18" length="11.20" shape="742.80,158.40 754.00,158.40"/>
    </edge>
    <edge id=":D20_0" function="internal">
        <lane id=":D20_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1607.20 748.05,1604.75 747.00,1603.00 745.25,1601.95 742.80,1601.60"/>
    </edge>
    <edge id=":D20_1" function="internal">
        <lane id=":D20_1_0" index="0" speed="11.18" length="14.40" shape="748.40,1607.20 748.40,1592.80"/>
    </edge>
    <edge id=":D20_2" function="internal">
        <lane id=":D20_2_0" index="0" speed="7.33" length="11.73" shape="748.40,1607.20 748.75,1603.35 749.80,1600.60 751.55,1598.95 754.00,1598.40"/>
    </edge>
    <edge id=":D20_3" function="internal">
        <lane id=":D20_3_0" index="0" speed="11.18" length="11.20" shape="754.00,1601.60 742.80,1601.60"/>
    </edge>
    <edge id=":D20_4" function="internal">
        <lane id=":D20_4_0" index="0" speed="7.33" length="2.51" shape="754.00,1601.60 751.55,1601.05"/>
    </edge>
    <edge id=":D20_7" function="internal">
        <lane id=":D20_7_0" index="0" speed="7.33" length="9.21" shape="751.55,1601.05 749.80,1599.40 748.75,1596.65 748.40,1592.80"/>
    </edge>
    <edge id=":D20_5" function="internal">
        <lane id=":D20_5_0" index="0" speed="6.51" length="9.03" shape="742.80,1598.40 745.25,1598.05 747.00,1597.00 748.05,1595.25 748.40,1592.80"/>
    </edge>
    <edge id=":D20_6" function="internal">
        <lane id=":D20_6_0" index="0" speed="11.18" length="11.20" shape="742.80,1598.40 754.00,1598.40"/>
    </edge>
    <edge id=":D21_0" function="internal">
        <lane id=":D21_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1687.20 748.05,1684.75 747.00,1683.00 745.25,1681.95 742.80,1681.60"/>
    </edge>
    <edge id=":D21_1" function="internal">
        <lane id=":D21_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1687.20 748.40,1676.00"/>
    </edge>
    <edge id=":D21_2" function="internal">
        <lane id=":D21_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1681.60 742.80,1681.60"/>
    </edge>
    <edge id=":D21_3" function="internal">
        <lane id=":D21_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1681.60 751.55,1681.25 750.15,1680.41"/>
    </edge>
    <edge id=":D21_4" function="internal">
        <lane id=":D21_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1680.41 749.80,1680.20 748.75,1678.45 748.40,1676.00"/>
    </edge>
    <edge id=":D22_0" function="internal">
        <lane id=":D22_0_0" index="0" speed="11.18" length="11.20" shape="748.40,1764.00 748.40,1752.80"/>
    </edge>
    <edge id=":D22_1" function="internal">
        <lane id=":D22_1_0" index="0" speed="6.51" length="4.11" shape="748.40,1764.00 748.75,1761.55 749.59,1760.15"/>
    </edge>
    <edge id=":D22_4" function="internal">
        <lane id=":D22_4_0" index="0" speed="6.51" length="4.93" shape="749.59,1760.15 749.80,1759.80 751.55,1758.75 754.00,1758.40"/>
    </edge>
    <edge id=":D22_2" function="internal">
        <lane id=":D22_2_0" index="0" speed="6.51" length="9.03" shape="742.80,1758.40 745.25,1758.05 747.00,1757.00 748.05,1755.25 748.40,1752.80"/>
    </edge>
    <edge id=":D22_3" function="internal">
        <lane id=":D22_3_0" index="0" speed="11.18" length="11.20" shape="742.80,1758.40 754.00,1758.40"/>
    </edge>
    <edge id=":D23_0" function="internal">
        <lane id=":D23_0_0" index="0" speed="6.51" length="9.03" shape="748.40,1847.20 748.05,1844.75 747.00,1843.00 745.25,1841.95 742.80,1841.60"/>
    </edge>
    <edge id=":D23_1" function="internal">
        <lane id=":D23_1_0" index="0" speed="11.18" length="11.20" shape="748.40,1847.20 748.40,1836.00"/>
    </edge>
    <edge id=":D23_2" function="internal">
        <lane id=":D23_2_0" index="0" speed="11.18" length="11.20" shape="754.00,1841.60 742.80,1841.60"/>
    </edge>
    <edge id=":D23_3" function="internal">
        <lane id=":D23_3_0" index="0" speed="6.51" length="4.11" shape="754.00,1841.60 751.55,1841.25 750.15,1840.41"/>
    </edge>
    <edge id=":D23_4" function="internal">
        <lane id=":D23_4_0" index="0" speed="6.51" length="4.93" shape="750.15,1840.41 749.80,1840.20 748.75,1838.45 748.40,1836.00"/>
    </edge>
    <edge id=":D24_0" function="internal">
        <lane id=":D24_0_0" index="0" speed="11.18" length="11.20" shape="748.40,1924.00 748.40,1912.80"/>
    </edge>
    <edge id=":D24_1" function="internal">
        <lane id=":D24_1_0" index="0" speed="6.51" length="4.11" shape="748.40,1924.00 748.75,1921.55 749.59,1920.15"/>
    </edge>
    <edge id=":D24_4" function="internal">
        <lane id=":D24_4_0" index="0" speed="6.51" length="4.93" shape="749.59,1920.15 749.80,1919.80 751.55,1918.75 754.00,1918.40"/>
    </edge>
    <edge id=":D24_2" function="internal">
        <lane id=":D24_2_0" index="0" speed="6.51" length="9.03" shape="742.80,1918.40 745.25,1918.05 747.00,1917.00 748.05,1915.25 748.40,1912.80"/>
    </edge>
    <edge id=":D24_3" function="internal">
        <lane id=":D24_3_0" index="0" speed="11.18" length="11.20" shape="742.80,1918.40 754.00,1918.40"/>
    </edge>
    <edge id=":D25_0" function="internal">
        <lane id=":D25_0_0" index="0" speed="6.51" length="9.03" shape="748.40,2007.20 748.05,2004.75 747.00,2003.00 745.25,2001.95 742.80,2001.60"/>
    </edge>
    <edge id=":D25_1" function="internal">
        <lane id=":D25_1_0" index="0" speed="11.18" length="11.20" shape="748.40,2007.20 748.40,1996.00"/>
    </edge>
    <edge id=":D25_2" function="internal">
        <lane id=":D25_2_0" index="0" speed="11.18" length="11.20" shape="754.00,2001.60 742.80,2001.60"/>
    </edge>
    <edge id=":D25_3" function="internal">
        <lane id=":D25_3_0" index="0" speed="6.51" length="4.11" shape="754.00,2001.60 751.55,2001.25 750.15,2000.41"/>
    </edge>
    <edge id=":D25_4" function="internal">
        <lane id=":D25_4_0" index="0" speed="6.51" length="4.93" shape="750.15,2000.41 749.80,2000.20 748.75,1998.45 748.40,1996.00"/>
    </edge>
    <edge id=":D26_0" function="internal">
        <lane id=":D26_0_0" index="0" speed="11.18" length="11.20" shape="748.40,2084.00 748.40,2072.80"/>
    </edge>
    <edge id=":D26_1" function="internal">
        <lane id=":D26_1_0" index="0" speed="6.51" length="4.11" shape="748.40,2084.00 748.75,2081.55 749.59,2080.15"/>
    </edge>
    <edge id=":D26_4" function="internal">
        <lane id=":D26_4_0" index="0" speed="6.51" length="4.93" shape="749.59,2080.15 749.80,2079.80 751.55,2078.75 754.00,2078.40"/>
    </edge>
    <edge id=":D26_2" function="internal">
        <lane id=":D26_2_0" index="0" speed="6.51" length="9.03" shape="742.80,2078.40 745.25,2078.05 747.00,2077.00 748.05,2075.25 748.40,2072.80"/>
    </edge>
    <edge id=":D26_3" function="internal">
        <lane id=":D26_3_0" index="0" speed="11.18" length="11.20" shape="742.80,2078.40 754.00,2078.40"/>
    </edge>
    <edge id=":D27_0" function="internal">
        <lane id=":D27_0_0" index="0" speed="6.51" length="9.03" shape="748.40,2167.20 748.05,2164.75 747.00,2163.00 745.25,2161.95 742.80,2161.60"/>
    </edge>
    <edge id=":D27_1" function="internal">
        <lane id=":D27_1_0" index="0" speed="11.18" length="11.20" shape="748.40,2167.20 748.40,2156.00"/>
    </edge>
    <edge id=":D27_2" function="internal">
        <lane id=":D27_2_0" index="0" speed="11.18" length="11.20" shape="754.00,2161.60 742.80,2161.60"/>
    </edge>
    <edge id=":D27_3" function="internal">
        <lane id=":D27_3_0" index="0" speed="6.51" length="4.11" shape="754.00,2161.60 751.55,2161.25 750.15,2160.41"/>
    </edge>
    <edge id=":D27_4" function="internal">
        <lane id=":D27_4_0" index="0" speed="6.51" length="4.93" shape="750.15,2160.41 749.80,2160.20 748.75,2158.45 748.40,2156.00"/>
    </edge>
    <edge id=":D28_0" function="internal">
        <lane id=":D28_0_0" index="0" speed="11.18" length="11.20" shape="748.40,2244.00 748.40,2232.80"/>
    </edge>
    <edge id=":D28_1" function="internal">
        <lane id=":D28_1_0" index="0" speed="6.51" length="4.11" shape="748.40,2244.00 748.75,2241.55 749.59,2240.15"/>
    </edge>
    <edge id=":D28_4" function="internal">
        <lane id=":D28_4_0" index="0" speed="6.51" length="4.93" shape="749.59,2240.15 749.80,2239.80 751.55,2238.75 754.00,2238.40"/>
    </edge>
    <edge id=":D28_2" function="internal">
        <lane id=":D28_2_0" index="0" speed="6.51" length="9.03" shape="742.80,2238.40 745.25,2238.05 747.00,2237.00 748.05,2235.25 748.40,2232.80"/>
    </edge>
    <edge id=":D28_3" function="internal">
        <lane id=":D28_3_0" index="0" speed="11.18" length="11.20" shape="742.80,2238.40 754.00,2238.40"/>
    </edge>
    <edge id=":D29_0" function="internal">
        <lane id=":D29_0_0" index="0" speed="6.51" length="9.03" shape="748.40,2327.20 748.05,2324.75 747.00,2323.00 745.25,2321.95 742.80,2321.60"/>
    </edge>
    <edge id=":D29_1" function="internal">
        <lane id=":D29_1_0" index="0" speed="11.18" length="11.20" shape="748.40,2327.20 748.40,2316.00"/>
    </edge>
    <edge id=":D29_2" function="internal">
        <lane id=":D29_2_0" index="0" speed="11.18" length="11.20" shape="754.00,2321.60 742.80,2321.60"/>
    </edge>
    <edge id=":D29_3" function="internal">
        <lane id=":D29_3_0" index="0" speed="6.51" length="4.11" shape="754.00,2321.60 751.55,2321.25 750.15,2320.41"/>
    </edge>
    <edge id=":D29_4" function="internal">
        <lane id=":D29_4_0" index="0" speed="6.51" length="4.93" shape="750.15,2320.41 749.80,2320.20 748.75,2318.45 748.40,2316.00"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="748.40,247.20 748.05,244.75 747.00,243.00 745.25,241.95 742.80,241.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="11.18" length="11.20" shape="748.40,247.20 748.40,236.00"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="11.18" length="11.20" shape="754.00,241.60 742.80,241.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="4.11" shape="754.00,241.60 751.55,241.25 750.15,240.41"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="4.93" shape="750.15,240.41 749.80,240.20 748.75,238.45 748.40,236.00"/>
    </edge>
    <edge id=":D30_0" function="internal">
        <lane id=":D30_0_0" index="0" speed="11.18" length="11.20" shape="754.00,2401.60 742.80,2401.60"/>
    </edge>
    <edge id=":D30_1" function="internal">
        <lane id=":D30_1_0" index="0" speed="7.33" length="2.51" shape="754.00,2401.60 751.55,2401.05"/>
    </edge>
    <edge id=":D30_4" function="internal">
        <lane id=":D30_4_0" index="0" speed="7.33" length="9.21" shape="751.55,2401.05 749.80,2399.40 748.75,2396.65 748.40,2392.80"/>
    </edge>
    <edge id=":D30_2" function="internal">
        <lane id=":D30_2_0" index="0" speed="6.51" length="9.03" shape="742.80,2398.40 745.25,2398.05 747.00,2397.00 748.05,2395.25 748.40,2392.80"/>
    </edge>
    <edge id=":D30_3" function="internal">
        <lane id=":D30_3_0" index="0" speed="11.18" length="11.20" shape="742.80,2398.40 754.00,2398.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="11.18" length="11.20" shape="748.40,324.00 748.40,312.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="6.51" length="4.11" shape="748.40,324.00 748.75,321.55 749.59,320.15"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.51" length="4.93" shape="749.59,320.15 749.80,319.80 751.55,318.75 754.00,318.40"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="6.51" length="9.03" shape="742.80,318.40 745.25,318.05 747.00,317.00 748.05,315.25 748.40,312.80"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="11.18" length="11.20" shape="742.80,318.40 754.00,318.40"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="748.40,407.20 748.05,404.75 747.00,403.00 745.25,401.95 742.80,401.60"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="11.18" length="11.20" shape="748.40,407.20 748.40,396.00"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="11.18" length="11.20" shape="754.00,401.60 742.80,401.60"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="6.51" length="4.11" shape="754.00,401.60 751.55,401.25 750.15,400.41"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="6.51" length="4.93" shape="750.15,400.41 749.80,400.20 748.75,398.45 748.40,396.00"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="11.18" length="11.20" shape="748.40,484.00 748.40,472.80"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="6.51" length="4.11" shape="748.40,484.00 748.75,481.55 749.59,480.15"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="6.51" length="4.93" shape="749.59,480.15 749.80,479.80 751.55,478.75 754.00,478.40"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="6.51" length="9.03" shape="742.80,478.40 745.25,478.05 747.00,477.00 748.05,475.25 748.40,472.80"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="11.18" length="11.20" shape="742.80,478.40 754.00,478.40"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="6.51" length="9.03" shape="748.40,567.20 748.05,564.75 747.00,563.00 745.25,561.95 742.80,561.60"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="11.18" length="11.20" shape="748.40,567.20 748.40,556.00"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="11.18" length="11.20" shape="754.00,561.60 742.80,561.60"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="6.51" length="4.11" shape="754.00,561.60 751.55,561.25 750.15,560.41"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="6.51" length="4.93" shape="750.15,560.41 749.80,560.20 748.75,558.45 748.40,556.00"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="11.18" length="11.20" shape="748.40,644.00 748.40,632.80"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="6.51" length="4.11" shape="748.40,644.00 748.75,641.55 749.59,640.15"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="6.51" length="4.93" shape="749.59,640.15 749.80,639.80 751.55,638.75 754.00,638.40"/>
    </edge>
    <edge id=":D8_2" function="internal">
        <lane id=":D8_2_0" index="0" speed="6.51" length="9.03" shape="742.80,638.40 745.25,638.05 747.00,637.00 748.05,635.25 748.40,632.80"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="11.18" length="11.20" shape="742.80,638.40 754.00,638.40"/>
    </edge>
    <edge id=":D9_0" function="internal">
        <lane id=":D9_0_0" index="0" speed="6.51" length="9.03" shape="748.40,727.20 748.05,724.75 747.00,723.00 745.25,721.95 742.80,721.60"/>
    </edge>
    <edge id=":D9_1" function="internal">
        <lane id=":D9_1_0" index="0" speed="11.18" length="11.20" shape="748.40,727.20 748.40,716.00"/>
    </edge>
    <edge id=":D9_2" function="internal">
        <lane id=":D9_2_0" index="0" speed="11.18" length="11.20" shape="754.00,721.60 742.80,721.60"/>
    </edge>
    <edge id=":D9_3" function="internal">
        <lane id=":D9_3_0" index="0" speed="6.51" length="4.11" shape="754.00,721.60 751.55,721.25 750.15,720.41"/>
    </edge>
    <edge id=":D9_4" function="internal">
        <lane id=":D9_4_0" index="0" speed="6.51" length="4.93" shape="750.15,720.41 749.80,720.20 748.75,718.45 748.40,716.00"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1.60 1004.75,1.95 1003.00,3.00 1001.95,4.75 1001.60,7.20"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1.60 996.00,1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="11.18" length="11.20" shape="996.00,-1.60 1007.20,-1.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="7.33" length="2.51" shape="996.00,-1.60 998.45,-1.05"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="7.33" length="9.21" shape="998.45,-1.05 1000.20,0.60 1001.25,3.35 1001.60,7.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,81.60 1004.75,81.95 1003.00,83.00 1001.95,84.75 1001.60,87.20"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,81.60 996.00,81.60"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,76.00 1001.60,87.20"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,76.00 1001.25,78.45 1000.41,79.85"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,79.85 1000.20,80.20 998.45,81.25 996.00,81.60"/>
    </edge>
    <edge id=":E10_0" function="internal">
        <lane id=":E10_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,801.60 1004.75,801.95 1003.00,803.00 1001.95,804.75 1001.60,807.20"/>
    </edge>
    <edge id=":E10_1" function="internal">
        <lane id=":E10_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,801.60 996.00,801.60"/>
    </edge>
    <edge id=":E10_2" function="internal">
        <lane id=":E10_2_0" index="0" speed="6.51" length="9.03" shape="1001.60,792.80 1001.95,795.25 1003.00,797.00 1004.75,798.05 1007.20,798.40"/>
    </edge>
    <edge id=":E10_3" function="internal">
        <lane id=":E10_3_0" index="0" speed="11.18" length="14.40" shape="1001.60,792.80 1001.60,807.20"/>
    </edge>
    <edge id=":E10_4" function="internal">
        <lane id=":E10_4_0" index="0" speed="7.33" length="11.73" shape="1001.60,792.80 1001.25,796.65 1000.20,799.40 998.45,801.05 996.00,801.60"/>
    </edge>
    <edge id=":E10_5" function="internal">
        <lane id=":E10_5_0" index="0" speed="11.18" length="11.20" shape="996.00,798.40 1007.20,798.40"/>
    </edge>
    <edge id=":E10_6" function="internal">
        <lane id=":E10_6_0" index="0" speed="7.33" length="2.51" shape="996.00,798.40 998.45,798.95"/>
    </edge>
    <edge id=":E10_7" function="internal">
        <lane id=":E10_7_0" index="0" speed="7.33" length="9.21" shape="998.45,798.95 1000.20,800.60 1001.25,803.35 1001.60,807.20"/>
    </edge>
    <edge id=":E11_0" function="internal">
        <lane id=":E11_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,881.60 1004.75,881.95 1003.00,883.00 1001.95,884.75 1001.60,887.20"/>
    </edge>
    <edge id=":E11_1" function="internal">
        <lane id=":E11_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,881.60 996.00,881.60"/>
    </edge>
    <edge id=":E11_2" function="internal">
        <lane id=":E11_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,876.00 1001.60,887.20"/>
    </edge>
    <edge id=":E11_3" function="internal">
        <lane id=":E11_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,876.00 1001.25,878.45 1000.41,879.85"/>
    </edge>
    <edge id=":E11_4" function="internal">
        <lane id=":E11_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,879.85 1000.20,880.20 998.45,881.25 996.00,881.60"/>
    </edge>
    <edge id=":E12_0" function="internal">
        <lane id=":E12_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,952.80 1001.95,955.25 1003.00,957.00 1004.75,958.05 1007.20,958.40"/>
    </edge>
    <edge id=":E12_1" function="internal">
        <lane id=":E12_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,952.80 1001.60,964.00"/>
    </edge>
    <edge id=":E12_2" function="internal">
        <lane id=":E12_2_0" index="0" speed="11.18" length="11.20" shape="996.00,958.40 1007.20,958.40"/>
    </edge>
    <edge id=":E12_3" function="internal">
        <lane id=":E12_3_0" index="0" speed="6.51" length="4.11" shape="996.00,958.40 998.45,958.75 999.85,959.59"/>
    </edge>
    <edge id=":E12_4" function="internal">
        <lane id=":E12_4_0" index="0" speed="6.51" length="4.93" shape="999.85,959.59 1000.20,959.80 1001.25,961.55 1001.60,964.00"/>
    </edge>
    <edge id=":E13_0" function="internal">
        <lane id=":E13_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1041.60 1004.75,1041.95 1003.00,1043.00 1001.95,1044.75 1001.60,1047.20"/>
    </edge>
    <edge id=":E13_1" function="internal">
        <lane id=":E13_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1041.60 996.00,1041.60"/>
    </edge>
    <edge id=":E13_2" function="internal">
        <lane id=":E13_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1036.00 1001.60,1047.20"/>
    </edge>
    <edge id=":E13_3" function="internal">
        <lane id=":E13_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1036.00 1001.25,1038.45 1000.41,1039.85"/>
    </edge>
    <edge id=":E13_4" function="internal">
        <lane id=":E13_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1039.85 1000.20,1040.20 998.45,1041.25 996.00,1041.60"/>
    </edge>
    <edge id=":E14_0" function="internal">
        <lane id=":E14_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,1112.80 1001.95,1115.25 1003.00,1117.00 1004.75,1118.05 1007.20,1118.40"/>
    </edge>
    <edge id=":E14_1" function="internal">
        <lane id=":E14_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,1112.80 1001.60,1124.00"/>
    </edge>
    <edge id=":E14_2" function="internal">
        <lane id=":E14_2_0" index="0" speed="11.18" length="11.20" shape="996.00,1118.40 1007.20,1118.40"/>
    </edge>
    <edge id=":E14_3" function="internal">
        <lane id=":E14_3_0" index="0" speed="6.51" length="4.11" shape="996.00,1118.40 998.45,1118.75 999.85,1119.59"/>
    </edge>
    <edge id=":E14_4" function="internal">
        <lane id=":E14_4_0" index="0" speed="6.51" length="4.93" shape="999.85,1119.59 1000.20,1119.80 1001.25,1121.55 1001.60,1124.00"/>
    </edge>
    <edge id=":E15_0" function="internal">
        <lane id=":E15_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1201.60 1004.75,1201.95 1003.00,1203.00 1001.95,1204.75 1001.60,1207.20"/>
    </edge>
    <edge id=":E15_1" function="internal">
        <lane id=":E15_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1201.60 996.00,1201.60"/>
    </edge>
    <edge id=":E15_2" function="internal">
        <lane id=":E15_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1196.00 1001.60,1207.20"/>
    </edge>
    <edge id=":E15_3" function="internal">
        <lane id=":E15_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1196.00 1001.25,1198.45 1000.41,1199.85"/>
    </edge>
    <edge id=":E15_4" function="internal">
        <lane id=":E15_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1199.85 1000.20,1200.20 998.45,1201.25 996.00,1201.60"/>
    </edge>
    <edge id=":E16_0" function="internal">
        <lane id=":E16_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,1272.80 1001.95,1275.25 1003.00,1277.00 1004.75,1278.05 1007.20,1278.40"/>
    </edge>
    <edge id=":E16_1" function="internal">
        <lane id=":E16_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,1272.80 1001.60,1284.00"/>
    </edge>
    <edge id=":E16_2" function="internal">
        <lane id=":E16_2_0" index="0" speed="11.18" length="11.20" shape="996.00,1278.40 1007.20,1278.40"/>
    </edge>
    <edge id=":E16_3" function="internal">
        <lane id=":E16_3_0" index="0" speed="6.51" length="4.11" shape="996.00,1278.40 998.45,1278.75 999.85,1279.59"/>
    </edge>
    <edge id=":E16_4" function="internal">
        <lane id=":E16_4_0" index="0" speed="6.51" length="4.93" shape="999.85,1279.59 1000.20,1279.80 1001.25,1281.55 1001.60,1284.00"/>
    </edge>
    <edge id=":E17_0" function="internal">
        <lane id=":E17_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1361.60 1004.75,1361.95 1003.00,1363.00 1001.95,1364.75 1001.60,1367.20"/>
    </edge>
    <edge id=":E17_1" function="internal">
        <lane id=":E17_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1361.60 996.00,1361.60"/>
    </edge>
    <edge id=":E17_2" function="internal">
        <lane id=":E17_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1356.00 1001.60,1367.20"/>
    </edge>
    <edge id=":E17_3" function="internal">
        <lane id=":E17_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1356.00 1001.25,1358.45 1000.41,1359.85"/>
    </edge>
    <edge id=":E17_4" function="internal">
        <lane id=":E17_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1359.85 1000.20,1360.20 998.45,1361.25 996.00,1361.60"/>
    </edge>
    <edge id=":E18_0" function="internal">
        <lane id=":E18_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,1432.80 1001.95,1435.25 1003.00,1437.00 1004.75,1438.05 1007.20,1438.40"/>
    </edge>
    <edge id=":E18_1" function="internal">
        <lane id=":E18_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,1432.80 1001.60,1444.00"/>
    </edge>
    <edge id=":E18_2" function="internal">
        <lane id=":E18_2_0" index="0" speed="11.18" length="11.20" shape="996.00,1438.40 1007.20,1438.40"/>
    </edge>
    <edge id=":E18_3" function="internal">
        <lane id=":E18_3_0" index="0" speed="6.51" length="4.11" shape="996.00,1438.40 998.45,1438.75 999.85,1439.59"/>
    </edge>
    <edge id=":E18_4" function="internal">
        <lane id=":E18_4_0" index="0" speed="6.51" length="4.93" shape="999.85,1439.59 1000.20,1439.80 1001.25,1441.55 1001.60,1444.00"/>
    </edge>
    <edge id=":E19_0" function="internal">
        <lane id=":E19_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1521.60 1004.75,1521.95 1003.00,1523.00 1001.95,1524.75 1001.60,1527.20"/>
    </edge>
    <edge id=":E19_1" function="internal">
        <lane id=":E19_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1521.60 996.00,1521.60"/>
    </edge>
    <edge id=":E19_2" function="internal">
        <lane id=":E19_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1516.00 1001.60,1527.20"/>
    </edge>
    <edge id=":E19_3" function="internal">
        <lane id=":E19_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1516.00 1001.25,1518.45 1000.41,1519.85"/>
    </edge>
    <edge id=":E19_4" function="internal">
        <lane id=":E19_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1519.85 1000.20,1520.20 998.45,1521.25 996.00,1521.60"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,152.80 1001.95,155.25 1003.00,157.00 1004.75,158.05 1007.20,158.40"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,152.80 1001.60,164.00"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="11.18" length="11.20" shape="996.00,158.40 1007.20,158.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="6.51" length="4.11" shape="996.00,158.40 998.45,158.75 999.85,159.59"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="4.93" shape="999.85,159.59 1000.20,159.80 1001.25,161.55 1001.60,164.00"/>
    </edge>
    <edge id=":E20_0" function="internal">
        <lane id=":E20_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1601.60 1004.75,1601.95 1003.00,1603.00 1001.95,1604.75 1001.60,1607.20"/>
    </edge>
    <edge id=":E20_1" function="internal">
        <lane id=":E20_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1601.60 996.00,1601.60"/>
    </edge>
    <edge id=":E20_2" function="internal">
        <lane id=":E20_2_0" index="0" speed="6.51" length="9.03" shape="1001.60,1592.80 1001.95,1595.25 1003.00,1597.00 1004.75,1598.05 1007.20,1598.40"/>
    </edge>
    <edge id=":E20_3" function="internal">
        <lane id=":E20_3_0" index="0" speed="11.18" length="14.40" shape="1001.60,1592.80 1001.60,1607.20"/>
    </edge>
    <edge id=":E20_4" function="internal">
        <lane id=":E20_4_0" index="0" speed="7.33" length="11.73" shape="1001.60,1592.80 1001.25,1596.65 1000.20,1599.40 998.45,1601.05 996.00,1601.60"/>
    </edge>
    <edge id=":E20_5" function="internal">
        <lane id=":E20_5_0" index="0" speed="11.18" length="11.20" shape="996.00,1598.40 1007.20,1598.40"/>
    </edge>
    <edge id=":E20_6" function="internal">
        <lane id=":E20_6_0" index="0" speed="7.33" length="2.51" shape="996.00,1598.40 998.45,1598.95"/>
    </edge>
    <edge id=":E20_7" function="internal">
        <lane id=":E20_7_0" index="0" speed="7.33" length="9.21" shape="998.45,1598.95 1000.20,1600.60 1001.25,1603.35 1001.60,1607.20"/>
    </edge>
    <edge id=":E21_0" function="internal">
        <lane id=":E21_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1681.60 1004.75,1681.95 1003.00,1683.00 1001.95,1684.75 1001.60,1687.20"/>
    </edge>
    <edge id=":E21_1" function="internal">
        <lane id=":E21_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1681.60 996.00,1681.60"/>
    </edge>
    <edge id=":E21_2" function="internal">
        <lane id=":E21_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1676.00 1001.60,1687.20"/>
    </edge>
    <edge id=":E21_3" function="internal">
        <lane id=":E21_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1676.00 1001.25,1678.45 1000.41,1679.85"/>
    </edge>
    <edge id=":E21_4" function="internal">
        <lane id=":E21_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1679.85 1000.20,1680.20 998.45,1681.25 996.00,1681.60"/>
    </edge>
    <edge id=":E22_0" function="internal">
        <lane id=":E22_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,1752.80 1001.95,1755.25 1003.00,1757.00 1004.75,1758.05 1007.20,1758.40"/>
    </edge>
    <edge id=":E22_1" function="internal">
        <lane id=":E22_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,1752.80 1001.60,1764.00"/>
    </edge>
    <edge id=":E22_2" function="internal">
        <lane id=":E22_2_0" index="0" speed="11.18" length="11.20" shape="996.00,1758.40 1007.20,1758.40"/>
    </edge>
    <edge id=":E22_3" function="internal">
        <lane id=":E22_3_0" index="0" speed="6.51" length="4.11" shape="996.00,1758.40 998.45,1758.75 999.85,1759.59"/>
    </edge>
    <edge id=":E22_4" function="internal">
        <lane id=":E22_4_0" index="0" speed="6.51" length="4.93" shape="999.85,1759.59 1000.20,1759.80 1001.25,1761.55 1001.60,1764.00"/>
    </edge>
    <edge id=":E23_0" function="internal">
        <lane id=":E23_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,1841.60 1004.75,1841.95 1003.00,1843.00 1001.95,1844.75 1001.60,1847.20"/>
    </edge>
    <edge id=":E23_1" function="internal">
        <lane id=":E23_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,1841.60 996.00,1841.60"/>
    </edge>
    <edge id=":E23_2" function="internal">
        <lane id=":E23_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1836.00 1001.60,1847.20"/>
    </edge>
    <edge id=":E23_3" function="internal">
        <lane id=":E23_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1836.00 1001.25,1838.45 1000.41,1839.85"/>
    </edge>
    <edge id=":E23_4" function="internal">
        <lane id=":E23_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1839.85 1000.20,1840.20 998.45,1841.25 996.00,1841.60"/>
    </edge>
    <edge id=":E24_0" function="internal">
        <lane id=":E24_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,1912.80 1001.95,1915.25 1003.00,1917.00 1004.75,1918.05 1007.20,1918.40"/>
    </edge>
    <edge id=":E24_1" function="internal">
        <lane id=":E24_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,1912.80 1001.60,1924.00"/>
    </edge>
    <edge id=":E24_2" function="internal">
        <lane id=":E24_2_0" index="0" speed="11.18" length="11.20" shape="996.00,1918.40 1007.20,1918.40"/>
    </edge>
    <edge id=":E24_3" function="internal">
        <lane id=":E24_3_0" index="0" speed="6.51" length="4.11" shape="996.00,1918.40 998.45,1918.75 999.85,1919.59"/>
    </edge>
    <edge id=":E24_4" function="internal">
        <lane id=":E24_4_0" index="0" speed="6.51" length="4.93" shape="999.85,1919.59 1000.20,1919.80 1001.25,1921.55 1001.60,1924.00"/>
    </edge>
    <edge id=":E25_0" function="internal">
        <lane id=":E25_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,2001.60 1004.75,2001.95 1003.00,2003.00 1001.95,2004.75 1001.60,2007.20"/>
    </edge>
    <edge id=":E25_1" function="internal">
        <lane id=":E25_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,2001.60 996.00,2001.60"/>
    </edge>
    <edge id=":E25_2" function="internal">
        <lane id=":E25_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,1996.00 1001.60,2007.20"/>
    </edge>
    <edge id=":E25_3" function="internal">
        <lane id=":E25_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,1996.00 1001.25,1998.45 1000.41,1999.85"/>
    </edge>
    <edge id=":E25_4" function="internal">
        <lane id=":E25_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,1999.85 1000.20,2000.20 998.45,2001.25 996.00,2001.60"/>
    </edge>
    <edge id=":E26_0" function="internal">
        <lane id=":E26_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,2072.80 1001.95,2075.25 1003.00,2077.00 1004.75,2078.05 1007.20,2078.40"/>
    </edge>
    <edge id=":E26_1" function="internal">
        <lane id=":E26_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,2072.80 1001.60,2084.00"/>
    </edge>
    <edge id=":E26_2" function="internal">
        <lane id=":E26_2_0" index="0" speed="11.18" length="11.20" shape="996.00,2078.40 1007.20,2078.40"/>
    </edge>
    <edge id=":E26_3" function="internal">
        <lane id=":E26_3_0" index="0" speed="6.51" length="4.11" shape="996.00,2078.40 998.45,2078.75 999.85,2079.59"/>
    </edge>
    <edge id=":E26_4" function="internal">
        <lane id=":E26_4_0" index="0" speed="6.51" length="4.93" shape="999.85,2079.59 1000.20,2079.80 1001.25,2081.55 1001.60,2084.00"/>
    </edge>
    <edge id=":E27_0" function="internal">
        <lane id=":E27_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,2161.60 1004.75,2161.95 1003.00,2163.00 1001.95,2164.75 1001.60,2167.20"/>
    </edge>
    <edge id=":E27_1" function="internal">
        <lane id=":E27_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,2161.60 996.00,2161.60"/>
    </edge>
    <edge id=":E27_2" function="internal">
        <lane id=":E27_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,2156.00 1001.60,2167.20"/>
    </edge>
    <edge id=":E27_3" function="internal">
        <lane id=":E27_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,2156.00 1001.25,2158.45 1000.41,2159.85"/>
    </edge>
    <edge id=":E27_4" function="internal">
        <lane id=":E27_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,2159.85 1000.20,2160.20 998.45,2161.25 996.00,2161.60"/>
    </edge>
    <edge id=":E28_0" function="internal">
        <lane id=":E28_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,2232.80 1001.95,2235.25 1003.00,2237.00 1004.75,2238.05 1007.20,2238.40"/>
    </edge>
    <edge id=":E28_1" function="internal">
        <lane id=":E28_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,2232.80 1001.60,2244.00"/>
    </edge>
    <edge id=":E28_2" function="internal">
        <lane id=":E28_2_0" index="0" speed="11.18" length="11.20" shape="996.00,2238.40 1007.20,2238.40"/>
    </edge>
    <edge id=":E28_3" function="internal">
        <lane id=":E28_3_0" index="0" speed="6.51" length="4.11" shape="996.00,2238.40 998.45,2238.75 999.85,2239.59"/>
    </edge>
    <edge id=":E28_4" function="internal">
        <lane id=":E28_4_0" index="0" speed="6.51" length="4.93" shape="999.85,2239.59 1000.20,2239.80 1001.25,2241.55 1001.60,2244.00"/>
    </edge>
    <edge id=":E29_0" function="internal">
        <lane id=":E29_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,2321.60 1004.75,2321.95 1003.00,2323.00 1001.95,2324.75 1001.60,2327.20"/>
    </edge>
    <edge id=":E29_1" function="internal">
        <lane id=":E29_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,2321.60 996.00,2321.60"/>
    </edge>
    <edge id=":E29_2" function="internal">
        <lane id=":E29_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,2316.00 1001.60,2327.20"/>
    </edge>
    <edge id=":E29_3" function="internal">
        <lane id=":E29_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,2316.00 1001.25,2318.45 1000.41,2319.85"/>
    </edge>
    <edge id=":E29_4" function="internal">
        <lane id=":E29_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,2319.85 1000.20,2320.20 998.45,2321.25 996.00,2321.60"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,241.60 1004.75,241.95 1003.00,243.00 1001.95,244.75 1001.60,247.20"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,241.60 996.00,241.60"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,236.00 1001.60,247.20"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,236.00 1001.25,238.45 1000.41,239.85"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,239.85 1000.20,240.20 998.45,241.25 996.00,241.60"/>
    </edge>
    <edge id=":E30_0" function="internal">
        <lane id=":E30_0_0" index="0" speed="11.18" length="11.20" shape="1007.20,2401.60 996.00,2401.60"/>
    </edge>
    <edge id=":E30_1" function="internal">
        <lane id=":E30_1_0" index="0" speed="6.51" length="9.03" shape="1001.60,2392.80 1001.95,2395.25 1003.00,2397.00 1004.75,2398.05 1007.20,2398.40"/>
    </edge>
    <edge id=":E30_2" function="internal">
        <lane id=":E30_2_0" index="0" speed="7.33" length="11.73" shape="1001.60,2392.80 1001.25,2396.65 1000.20,2399.40 998.45,2401.05 996.00,2401.60"/>
    </edge>
    <edge id=":E30_3" function="internal">
        <lane id=":E30_3_0" index="0" speed="11.18" length="11.20" shape="996.00,2398.40 1007.20,2398.40"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,312.80 1001.95,315.25 1003.00,317.00 1004.75,318.05 1007.20,318.40"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,312.80 1001.60,324.00"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="11.18" length="11.20" shape="996.00,318.40 1007.20,318.40"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="6.51" length="4.11" shape="996.00,318.40 998.45,318.75 999.85,319.59"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="4.93" shape="999.85,319.59 1000.20,319.80 1001.25,321.55 1001.60,324.00"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,401.60 1004.75,401.95 1003.00,403.00 1001.95,404.75 1001.60,407.20"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,401.60 996.00,401.60"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,396.00 1001.60,407.20"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,396.00 1001.25,398.45 1000.41,399.85"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,399.85 1000.20,400.20 998.45,401.25 996.00,401.60"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,472.80 1001.95,475.25 1003.00,477.00 1004.75,478.05 1007.20,478.40"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,472.80 1001.60,484.00"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="11.18" length="11.20" shape="996.00,478.40 1007.20,478.40"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="6.51" length="4.11" shape="996.00,478.40 998.45,478.75 999.85,479.59"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="6.51" length="4.93" shape="999.85,479.59 1000.20,479.80 1001.25,481.55 1001.60,484.00"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,561.60 1004.75,561.95 1003.00,563.00 1001.95,564.75 1001.60,567.20"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,561.60 996.00,561.60"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,556.00 1001.60,567.20"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,556.00 1001.25,558.45 1000.41,559.85"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,559.85 1000.20,560.20 998.45,561.25 996.00,561.60"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="6.51" length="9.03" shape="1001.60,632.80 1001.95,635.25 1003.00,637.00 1004.75,638.05 1007.20,638.40"/>
    </edge>
    <edge id=":E8_1" function="internal">
        <lane id=":E8_1_0" index="0" speed="11.18" length="11.20" shape="1001.60,632.80 1001.60,644.00"/>
    </edge>
    <edge id=":E8_2" function="internal">
        <lane id=":E8_2_0" index="0" speed="11.18" length="11.20" shape="996.00,638.40 1007.20,638.40"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="6.51" length="4.11" shape="996.00,638.40 998.45,638.75 999.85,639.59"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="6.51" length="4.93" shape="999.85,639.59 1000.20,639.80 1001.25,641.55 1001.60,644.00"/>
    </edge>
    <edge id=":E9_0" function="internal">
        <lane id=":E9_0_0" index="0" speed="6.51" length="9.03" shape="1007.20,721.60 1004.75,721.95 1003.00,723.00 1001.95,724.75 1001.60,727.20"/>
    </edge>
    <edge id=":E9_1" function="internal">
        <lane id=":E9_1_0" index="0" speed="11.18" length="11.20" shape="1007.20,721.60 996.00,721.60"/>
    </edge>
    <edge id=":E9_2" function="internal">
        <lane id=":E9_2_0" index="0" speed="11.18" length="11.20" shape="1001.60,716.00 1001.60,727.20"/>
    </edge>
    <edge id=":E9_3" function="internal">
        <lane id=":E9_3_0" index="0" speed="6.51" length="4.11" shape="1001.60,716.00 1001.25,718.45 1000.41,719.85"/>
    </edge>
    <edge id=":E9_4" function="internal">
        <lane id=":E9_4_0" index="0" speed="6.51" length="4.93" shape="1000.41,719.85 1000.20,720.20 998.45,721.25 996.00,721.60"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,7.20 1248.05,4.75 1247.00,3.00 1245.25,1.95 1242.80,1.60"/>
    </edge>
    <edge id=":F0_1" function="internal">
        <lane id=":F0_1_0" index="0" speed="7.33" length="11.73" shape="1248.40,7.20 1248.75,3.35 1249.80,0.60 1251.55,-1.05 1254.00,-1.60"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1.60 1242.80,1.60"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,-1.60 1254.00,-1.60"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,87.20 1248.05,84.75 1247.00,83.00 1245.25,81.95 1242.80,81.60"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,87.20 1248.40,76.00"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,81.60 1242.80,81.60"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,81.60 1251.55,81.25 1250.15,80.41"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,80.41 1249.80,80.20 1248.75,78.45 1248.40,76.00"/>
    </edge>
    <edge id=":F10_0" function="internal">
        <lane id=":F10_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,807.20 1248.05,804.75 1247.00,803.00 1245.25,801.95 1242.80,801.60"/>
    </edge>
    <edge id=":F10_1" function="internal">
        <lane id=":F10_1_0" index="0" speed="11.18" length="14.40" shape="1248.40,807.20 1248.40,792.80"/>
    </edge>
    <edge id=":F10_2" function="internal">
        <lane id=":F10_2_0" index="0" speed="7.33" length="11.73" shape="1248.40,807.20 1248.75,803.35 1249.80,800.60 1251.55,798.95 1254.00,798.40"/>
    </edge>
    <edge id=":F10_3" function="internal">
        <lane id=":F10_3_0" index="0" speed="11.18" length="11.20" shape="1254.00,801.60 1242.80,801.60"/>
    </edge>
    <edge id=":F10_4" function="internal">
        <lane id=":F10_4_0" index="0" speed="7.33" length="2.51" shape="1254.00,801.60 1251.55,801.05"/>
    </edge>
    <edge id=":F10_7" function="internal">
        <lane id=":F10_7_0" index="0" speed="7.33" length="9.21" shape="1251.55,801.05 1249.80,799.40 1248.75,796.65 1248.40,792.80"/>
    </edge>
    <edge id=":F10_5" function="internal">
        <lane id=":F10_5_0" index="0" speed="6.51" length="9.03" shape="1242.80,798.40 1245.25,798.05 1247.00,797.00 1248.05,795.25 1248.40,792.80"/>
    </edge>
    <edge id=":F10_6" function="internal">
        <lane id=":F10_6_0" index="0" speed="11.18" length="11.20" shape="1242.80,798.40 1254.00,798.40"/>
    </edge>
    <edge id=":F11_0" function="internal">
        <lane id=":F11_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,887.20 1248.05,884.75 1247.00,883.00 1245.25,881.95 1242.80,881.60"/>
    </edge>
    <edge id=":F11_1" function="internal">
        <lane id=":F11_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,887.20 1248.40,876.00"/>
    </edge>
    <edge id=":F11_2" function="internal">
        <lane id=":F11_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,881.60 1242.80,881.60"/>
    </edge>
    <edge id=":F11_3" function="internal">
        <lane id=":F11_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,881.60 1251.55,881.25 1250.15,880.41"/>
    </edge>
    <edge id=":F11_4" function="internal">
        <lane id=":F11_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,880.41 1249.80,880.20 1248.75,878.45 1248.40,876.00"/>
    </edge>
    <edge id=":F12_0" function="internal">
        <lane id=":F12_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,964.00 1248.40,952.80"/>
    </edge>
    <edge id=":F12_1" function="internal">
        <lane id=":F12_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,964.00 1248.75,961.55 1249.59,960.15"/>
    </edge>
    <edge id=":F12_4" function="internal">
        <lane id=":F12_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,960.15 1249.80,959.80 1251.55,958.75 1254.00,958.40"/>
    </edge>
    <edge id=":F12_2" function="internal">
        <lane id=":F12_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,958.40 1245.25,958.05 1247.00,957.00 1248.05,955.25 1248.40,952.80"/>
    </edge>
    <edge id=":F12_3" function="internal">
        <lane id=":F12_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,958.40 1254.00,958.40"/>
    </edge>
    <edge id=":F13_0" function="internal">
        <lane id=":F13_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1047.20 1248.05,1044.75 1247.00,1043.00 1245.25,1041.95 1242.80,1041.60"/>
    </edge>
    <edge id=":F13_1" function="internal">
        <lane id=":F13_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1047.20 1248.40,1036.00"/>
    </edge>
    <edge id=":F13_2" function="internal">
        <lane id=":F13_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1041.60 1242.80,1041.60"/>
    </edge>
    <edge id=":F13_3" function="internal">
        <lane id=":F13_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1041.60 1251.55,1041.25 1250.15,1040.41"/>
    </edge>
    <edge id=":F13_4" function="internal">
        <lane id=":F13_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1040.41 1249.80,1040.20 1248.75,1038.45 1248.40,1036.00"/>
    </edge>
    <edge id=":F14_0" function="internal">
        <lane id=":F14_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,1124.00 1248.40,1112.80"/>
    </edge>
    <edge id=":F14_1" function="internal">
        <lane id=":F14_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,1124.00 1248.75,1121.55 1249.59,1120.15"/>
    </edge>
    <edge id=":F14_4" function="internal">
        <lane id=":F14_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,1120.15 1249.80,1119.80 1251.55,1118.75 1254.00,1118.40"/>
    </edge>
    <edge id=":F14_2" function="internal">
        <lane id=":F14_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,1118.40 1245.25,1118.05 1247.00,1117.00 1248.05,1115.25 1248.40,1112.80"/>
    </edge>
    <edge id=":F14_3" function="internal">
        <lane id=":F14_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,1118.40 1254.00,1118.40"/>
    </edge>
    <edge id=":F15_0" function="internal">
        <lane id=":F15_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1207.20 1248.05,1204.75 1247.00,1203.00 1245.25,1201.95 1242.80,1201.60"/>
    </edge>
    <edge id=":F15_1" function="internal">
        <lane id=":F15_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1207.20 1248.40,1196.00"/>
    </edge>
    <edge id=":F15_2" function="internal">
        <lane id=":F15_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1201.60 1242.80,1201.60"/>
    </edge>
    <edge id=":F15_3" function="internal">
        <lane id=":F15_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1201.60 1251.55,1201.25 1250.15,1200.41"/>
    </edge>
    <edge id=":F15_4" function="internal">
        <lane id=":F15_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1200.41 1249.80,1200.20 1248.75,1198.45 1248.40,1196.00"/>
    </edge>
    <edge id=":F16_0" function="internal">
        <lane id=":F16_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,1284.00 1248.40,1272.80"/>
    </edge>
    <edge id=":F16_1" function="internal">
        <lane id=":F16_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,1284.00 1248.75,1281.55 1249.59,1280.15"/>
    </edge>
    <edge id=":F16_4" function="internal">
        <lane id=":F16_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,1280.15 1249.80,1279.80 1251.55,1278.75 1254.00,1278.40"/>
    </edge>
    <edge id=":F16_2" function="internal">
        <lane id=":F16_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,1278.40 1245.25,1278.05 1247.00,1277.00 1248.05,1275.25 1248.40,1272.80"/>
    </edge>
    <edge id=":F16_3" function="internal">
        <lane id=":F16_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,1278.40 1254.00,1278.40"/>
    </edge>
    <edge id=":F17_0" function="internal">
        <lane id=":F17_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1367.20 1248.05,1364.75 1247.00,1363.00 1245.25,1361.95 1242.80,1361.60"/>
    </edge>
    <edge id=":F17_1" function="internal">
        <lane id=":F17_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1367.20 1248.40,1356.00"/>
    </edge>
    <edge id=":F17_2" function="internal">
        <lane id=":F17_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1361.60 1242.80,1361.60"/>
    </edge>
    <edge id=":F17_3" function="internal">
        <lane id=":F17_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1361.60 1251.55,1361.25 1250.15,1360.41"/>
    </edge>
    <edge id=":F17_4" function="internal">
        <lane id=":F17_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1360.41 1249.80,1360.20 1248.75,1358.45 1248.40,1356.00"/>
    </edge>
    <edge id=":F18_0" function="internal">
        <lane id=":F18_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,1444.00 1248.40,1432.80"/>
    </edge>
    <edge id=":F18_1" function="internal">
        <lane id=":F18_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,1444.00 1248.75,1441.55 1249.59,1440.15"/>
    </edge>
    <edge id=":F18_4" function="internal">
        <lane id=":F18_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,1440.15 1249.80,1439.80 1251.55,1438.75 1254.00,1438.40"/>
    </edge>
    <edge id=":F18_2" function="internal">
        <lane id=":F18_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,1438.40 1245.25,1438.05 1247.00,1437.00 1248.05,1435.25 1248.40,1432.80"/>
    </edge>
    <edge id=":F18_3" function="internal">
        <lane id=":F18_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,1438.40 1254.00,1438.40"/>
    </edge>
    <edge id=":F19_0" function="internal">
        <lane id=":F19_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1527.20 1248.05,1524.75 1247.00,1523.00 1245.25,1521.95 1242.80,1521.60"/>
    </edge>
    <edge id=":F19_1" function="internal">
        <lane id=":F19_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1527.20 1248.40,1516.00"/>
    </edge>
    <edge id=":F19_2" function="internal">
        <lane id=":F19_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1521.60 1242.80,1521.60"/>
    </edge>
    <edge id=":F19_3" function="internal">
        <lane id=":F19_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1521.60 1251.55,1521.25 1250.15,1520.41"/>
    </edge>
    <edge id=":F19_4" function="internal">
        <lane id=":F19_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1520.41 1249.80,1520.20 1248.75,1518.45 1248.40,1516.00"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,164.00 1248.40,152.80"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,164.00 1248.75,161.55 1249.59,160.15"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,160.15 1249.80,159.80 1251.55,158.75 1254.00,158.40"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,158.40 1245.25,158.05 1247.00,157.00 1248.05,155.25 1248.40,152.80"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,158.40 1254.00,158.40"/>
    </edge>
    <edge id=":F20_0" function="internal">
        <lane id=":F20_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1607.20 1248.05,1604.75 1247.00,1603.00 1245.25,1601.95 1242.80,1601.60"/>
    </edge>
    <edge id=":F20_1" function="internal">
        <lane id=":F20_1_0" index="0" speed="11.18" length="14.40" shape="1248.40,1607.20 1248.40,1592.80"/>
    </edge>
    <edge id=":F20_2" function="internal">
        <lane id=":F20_2_0" index="0" speed="7.33" length="11.73" shape="1248.40,1607.20 1248.75,1603.35 1249.80,1600.60 1251.55,1598.95 1254.00,1598.40"/>
    </edge>
    <edge id=":F20_3" function="internal">
        <lane id=":F20_3_0" index="0" speed="11.18" length="11.20" shape="1254.00,1601.60 1242.80,1601.60"/>
    </edge>
    <edge id=":F20_4" function="internal">
        <lane id=":F20_4_0" index="0" speed="7.33" length="2.51" shape="1254.00,1601.60 1251.55,1601.05"/>
    </edge>
    <edge id=":F20_7" function="internal">
        <lane id=":F20_7_0" index="0" speed="7.33" length="9.21" shape="1251.55,1601.05 1249.80,1599.40 1248.75,1596.65 1248.40,1592.80"/>
    </edge>
    <edge id=":F20_5" function="internal">
        <lane id=":F20_5_0" index="0" speed="6.51" length="9.03" shape="1242.80,1598.40 1245.25,1598.05 1247.00,1597.00 1248.05,1595.25 1248.40,1592.80"/>
    </edge>
    <edge id=":F20_6" function="internal">
        <lane id=":F20_6_0" index="0" speed="11.18" length="11.20" shape="1242.80,1598.40 1254.00,1598.40"/>
    </edge>
    <edge id=":F21_0" function="internal">
        <lane id=":F21_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1687.20 1248.05,1684.75 1247.00,1683.00 1245.25,1681.95 1242.80,1681.60"/>
    </edge>
    <edge id=":F21_1" function="internal">
        <lane id=":F21_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1687.20 1248.40,1676.00"/>
    </edge>
    <edge id=":F21_2" function="internal">
        <lane id=":F21_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1681.60 1242.80,1681.60"/>
    </edge>
    <edge id=":F21_3" function="internal">
        <lane id=":F21_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1681.60 1251.55,1681.25 1250.15,1680.41"/>
    </edge>
    <edge id=":F21_4" function="internal">
        <lane id=":F21_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1680.41 1249.80,1680.20 1248.75,1678.45 1248.40,1676.00"/>
    </edge>
    <edge id=":F22_0" function="internal">
        <lane id=":F22_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,1764.00 1248.40,1752.80"/>
    </edge>
    <edge id=":F22_1" function="internal">
        <lane id=":F22_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,1764.00 1248.75,1761.55 1249.59,1760.15"/>
    </edge>
    <edge id=":F22_4" function="internal">
        <lane id=":F22_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,1760.15 1249.80,1759.80 1251.55,1758.75 1254.00,1758.40"/>
    </edge>
    <edge id=":F22_2" function="internal">
        <lane id=":F22_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,1758.40 1245.25,1758.05 1247.00,1757.00 1248.05,1755.25 1248.40,1752.80"/>
    </edge>
    <edge id=":F22_3" function="internal">
        <lane id=":F22_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,1758.40 1254.00,1758.40"/>
    </edge>
    <edge id=":F23_0" function="internal">
        <lane id=":F23_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,1847.20 1248.05,1844.75 1247.00,1843.00 1245.25,1841.95 1242.80,1841.60"/>
    </edge>
    <edge id=":F23_1" function="internal">
        <lane id=":F23_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,1847.20 1248.40,1836.00"/>
    </edge>
    <edge id=":F23_2" function="internal">
        <lane id=":F23_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,1841.60 1242.80,1841.60"/>
    </edge>
    <edge id=":F23_3" function="internal">
        <lane id=":F23_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,1841.60 1251.55,1841.25 1250.15,1840.41"/>
    </edge>
    <edge id=":F23_4" function="internal">
        <lane id=":F23_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,1840.41 1249.80,1840.20 1248.75,1838.45 1248.40,1836.00"/>
    </edge>
    <edge id=":F24_0" function="internal">
        <lane id=":F24_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,1924.00 1248.40,1912.80"/>
    </edge>
    <edge id=":F24_1" function="internal">
        <lane id=":F24_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,1924.00 1248.75,1921.55 1249.59,1920.15"/>
    </edge>
    <edge id=":F24_4" function="internal">
        <lane id=":F24_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,1920.15 1249.80,1919.80 1251.55,1918.75 1254.00,1918.40"/>
    </edge>
    <edge id=":F24_2" function="internal">
        <lane id=":F24_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,1918.40 1245.25,1918.05 1247.00,1917.00 1248.05,1915.25 1248.40,1912.80"/>
    </edge>
    <edge id=":F24_3" function="internal">
        <lane id=":F24_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,1918.40 1254.00,1918.40"/>
    </edge>
    <edge id=":F25_0" function="internal">
        <lane id=":F25_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,2007.20 1248.05,2004.75 1247.00,2003.00 1245.25,2001.95 1242.80,2001.60"/>
    </edge>
    <edge id=":F25_1" function="internal">
        <lane id=":F25_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,2007.20 1248.40,1996.00"/>
    </edge>
    <edge id=":F25_2" function="internal">
        <lane id=":F25_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,2001.60 1242.80,2001.60"/>
    </edge>
    <edge id=":F25_3" function="internal">
        <lane id=":F25_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,2001.60 1251.55,2001.25 1250.15,2000.41"/>
    </edge>
    <edge id=":F25_4" function="internal">
        <lane id=":F25_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,2000.41 1249.80,2000.20 1248.75,1998.45 1248.40,1996.00"/>
    </edge>
    <edge id=":F26_0" function="internal">
        <lane id=":F26_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,2084.00 1248.40,2072.80"/>
    </edge>
    <edge id=":F26_1" function="internal">
        <lane id=":F26_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,2084.00 1248.75,2081.55 1249.59,2080.15"/>
    </edge>
    <edge id=":F26_4" function="internal">
        <lane id=":F26_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,2080.15 1249.80,2079.80 1251.55,2078.75 1254.00,2078.40"/>
    </edge>
    <edge id=":F26_2" function="internal">
        <lane id=":F26_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,2078.40 1245.25,2078.05 1247.00,2077.00 1248.05,2075.25 1248.40,2072.80"/>
    </edge>
    <edge id=":F26_3" function="internal">
        <lane id=":F26_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,2078.40 1254.00,2078.40"/>
    </edge>
    <edge id=":F27_0" function="internal">
        <lane id=":F27_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,2167.20 1248.05,2164.75 1247.00,2163.00 1245.25,2161.95 1242.80,2161.60"/>
    </edge>
    <edge id=":F27_1" function="internal">
        <lane id=":F27_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,2167.20 1248.40,2156.00"/>
    </edge>
    <edge id=":F27_2" function="internal">
        <lane id=":F27_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,2161.60 1242.80,2161.60"/>
    </edge>
    <edge id=":F27_3" function="internal">
        <lane id=":F27_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,2161.60 1251.55,2161.25 1250.15,2160.41"/>
    </edge>
    <edge id=":F27_4" function="internal">
        <lane id=":F27_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,2160.41 1249.80,2160.20 1248.75,2158.45 1248.40,2156.00"/>
    </edge>
    <edge id=":F28_0" function="internal">
        <lane id=":F28_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,2244.00 1248.40,2232.80"/>
    </edge>
    <edge id=":F28_1" function="internal">
        <lane id=":F28_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,2244.00 1248.75,2241.55 1249.59,2240.15"/>
    </edge>
    <edge id=":F28_4" function="internal">
        <lane id=":F28_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,2240.15 1249.80,2239.80 1251.55,2238.75 1254.00,2238.40"/>
    </edge>
    <edge id=":F28_2" function="internal">
        <lane id=":F28_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,2238.40 1245.25,2238.05 1247.00,2237.00 1248.05,2235.25 1248.40,2232.80"/>
    </edge>
    <edge id=":F28_3" function="internal">
        <lane id=":F28_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,2238.40 1254.00,2238.40"/>
    </edge>
    <edge id=":F29_0" function="internal">
        <lane id=":F29_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,2327.20 1248.05,2324.75 1247.00,2323.00 1245.25,2321.95 1242.80,2321.60"/>
    </edge>
    <edge id=":F29_1" function="internal">
        <lane id=":F29_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,2327.20 1248.40,2316.00"/>
    </edge>
    <edge id=":F29_2" function="internal">
        <lane id=":F29_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,2321.60 1242.80,2321.60"/>
    </edge>
    <edge id=":F29_3" function="internal">
        <lane id=":F29_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,2321.60 1251.55,2321.25 1250.15,2320.41"/>
    </edge>
    <edge id=":F29_4" function="internal">
        <lane id=":F29_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,2320.41 1249.80,2320.20 1248.75,2318.45 1248.40,2316.00"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,247.20 1248.05,244.75 1247.00,243.00 1245.25,241.95 1242.80,241.60"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,247.20 1248.40,236.00"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,241.60 1242.80,241.60"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,241.60 1251.55,241.25 1250.15,240.41"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,240.41 1249.80,240.20 1248.75,238.45 1248.40,236.00"/>
    </edge>
    <edge id=":F30_0" function="internal">
        <lane id=":F30_0_0" index="0" speed="11.18" length="11.20" shape="1254.00,2401.60 1242.80,2401.60"/>
    </edge>
    <edge id=":F30_1" function="internal">
        <lane id=":F30_1_0" index="0" speed="7.33" length="2.51" shape="1254.00,2401.60 1251.55,2401.05"/>
    </edge>
    <edge id=":F30_4" function="internal">
        <lane id=":F30_4_0" index="0" speed="7.33" length="9.21" shape="1251.55,2401.05 1249.80,2399.40 1248.75,2396.65 1248.40,2392.80"/>
    </edge>
    <edge id=":F30_2" function="internal">
        <lane id=":F30_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,2398.40 1245.25,2398.05 1247.00,2397.00 1248.05,2395.25 1248.40,2392.80"/>
    </edge>
    <edge id=":F30_3" function="internal">
        <lane id=":F30_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,2398.40 1254.00,2398.40"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,324.00 1248.40,312.80"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,324.00 1248.75,321.55 1249.59,320.15"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,320.15 1249.80,319.80 1251.55,318.75 1254.00,318.40"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,318.40 1245.25,318.05 1247.00,317.00 1248.05,315.25 1248.40,312.80"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,318.40 1254.00,318.40"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,407.20 1248.05,404.75 1247.00,403.00 1245.25,401.95 1242.80,401.60"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,407.20 1248.40,396.00"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,401.60 1242.80,401.60"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,401.60 1251.55,401.25 1250.15,400.41"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,400.41 1249.80,400.20 1248.75,398.45 1248.40,396.00"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,484.00 1248.40,472.80"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,484.00 1248.75,481.55 1249.59,480.15"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,480.15 1249.80,479.80 1251.55,478.75 1254.00,478.40"/>
    </edge>
    <edge id=":F6_2" function="internal">
        <lane id=":F6_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,478.40 1245.25,478.05 1247.00,477.00 1248.05,475.25 1248.40,472.80"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,478.40 1254.00,478.40"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,567.20 1248.05,564.75 1247.00,563.00 1245.25,561.95 1242.80,561.60"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,567.20 1248.40,556.00"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,561.60 1242.80,561.60"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,561.60 1251.55,561.25 1250.15,560.41"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,560.41 1249.80,560.20 1248.75,558.45 1248.40,556.00"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="11.18" length="11.20" shape="1248.40,644.00 1248.40,632.80"/>
    </edge>
    <edge id=":F8_1" function="internal">
        <lane id=":F8_1_0" index="0" speed="6.51" length="4.11" shape="1248.40,644.00 1248.75,641.55 1249.59,640.15"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="6.51" length="4.93" shape="1249.59,640.15 1249.80,639.80 1251.55,638.75 1254.00,638.40"/>
    </edge>
    <edge id=":F8_2" function="internal">
        <lane id=":F8_2_0" index="0" speed="6.51" length="9.03" shape="1242.80,638.40 1245.25,638.05 1247.00,637.00 1248.05,635.25 1248.40,632.80"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="11.18" length="11.20" shape="1242.80,638.40 1254.00,638.40"/>
    </edge>
    <edge id=":F9_0" function="internal">
        <lane id=":F9_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,727.20 1248.05,724.75 1247.00,723.00 1245.25,721.95 1242.80,721.60"/>
    </edge>
    <edge id=":F9_1" function="internal">
        <lane id=":F9_1_0" index="0" speed="11.18" length="11.20" shape="1248.40,727.20 1248.40,716.00"/>
    </edge>
    <edge id=":F9_2" function="internal">
        <lane id=":F9_2_0" index="0" speed="11.18" length="11.20" shape="1254.00,721.60 1242.80,721.60"/>
    </edge>
    <edge id=":F9_3" function="internal">
        <lane id=":F9_3_0" index="0" speed="6.51" length="4.11" shape="1254.00,721.60 1251.55,721.25 1250.15,720.41"/>
    </edge>
    <edge id=":F9_4" function="internal">
        <lane id=":F9_4_0" index="0" speed="6.51" length="4.93" shape="1250.15,720.41 1249.80,720.20 1248.75,718.45 1248.40,716.00"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1.60 1504.75,1.95 1503.00,3.00 1501.95,4.75 1501.60,7.20"/>
    </edge>
    <edge id=":G0_1" function="internal">
        <lane id=":G0_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1.60 1496.00,1.60"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,-1.60 1507.20,-1.60"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="7.33" length="2.51" shape="1496.00,-1.60 1498.45,-1.05"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="7.33" length="9.21" shape="1498.45,-1.05 1500.20,0.60 1501.25,3.35 1501.60,7.20"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,81.60 1504.75,81.95 1503.00,83.00 1501.95,84.75 1501.60,87.20"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,81.60 1496.00,81.60"/>
    </edge>
    <edge id=":G1_2" function="internal">
        <lane id=":G1_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,76.00 1501.60,87.20"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,76.00 1501.25,78.45 1500.41,79.85"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,79.85 1500.20,80.20 1498.45,81.25 1496.00,81.60"/>
    </edge>
    <edge id=":G10_0" function="internal">
        <lane id=":G10_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,801.60 1504.75,801.95 1503.00,803.00 1501.95,804.75 1501.60,807.20"/>
    </edge>
    <edge id=":G10_1" function="internal">
        <lane id=":G10_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,801.60 1496.00,801.60"/>
    </edge>
    <edge id=":G10_2" function="internal">
        <lane id=":G10_2_0" index="0" speed="6.51" length="9.03" shape="1501.60,792.80 1501.95,795.25 1503.00,797.00 1504.75,798.05 1507.20,798.40"/>
    </edge>
    <edge id=":G10_3" function="internal">
        <lane id=":G10_3_0" index="0" speed="11.18" length="14.40" shape="1501.60,792.80 1501.60,807.20"/>
    </edge>
    <edge id=":G10_4" function="internal">
        <lane id=":G10_4_0" index="0" speed="7.33" length="11.73" shape="1501.60,792.80 1501.25,796.65 1500.20,799.40 1498.45,801.05 1496.00,801.60"/>
    </edge>
    <edge id=":G10_5" function="internal">
        <lane id=":G10_5_0" index="0" speed="11.18" length="11.20" shape="1496.00,798.40 1507.20,798.40"/>
    </edge>
    <edge id=":G10_6" function="internal">
        <lane id=":G10_6_0" index="0" speed="7.33" length="2.51" shape="1496.00,798.40 1498.45,798.95"/>
    </edge>
    <edge id=":G10_7" function="internal">
        <lane id=":G10_7_0" index="0" speed="7.33" length="9.21" shape="1498.45,798.95 1500.20,800.60 1501.25,803.35 1501.60,807.20"/>
    </edge>
    <edge id=":G11_0" function="internal">
        <lane id=":G11_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,881.60 1504.75,881.95 1503.00,883.00 1501.95,884.75 1501.60,887.20"/>
    </edge>
    <edge id=":G11_1" function="internal">
        <lane id=":G11_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,881.60 1496.00,881.60"/>
    </edge>
    <edge id=":G11_2" function="internal">
        <lane id=":G11_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,876.00 1501.60,887.20"/>
    </edge>
    <edge id=":G11_3" function="internal">
        <lane id=":G11_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,876.00 1501.25,878.45 1500.41,879.85"/>
    </edge>
    <edge id=":G11_4" function="internal">
        <lane id=":G11_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,879.85 1500.20,880.20 1498.45,881.25 1496.00,881.60"/>
    </edge>
    <edge id=":G12_0" function="internal">
        <lane id=":G12_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,952.80 1501.95,955.25 1503.00,957.00 1504.75,958.05 1507.20,958.40"/>
    </edge>
    <edge id=":G12_1" function="internal">
        <lane id=":G12_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,952.80 1501.60,964.00"/>
    </edge>
    <edge id=":G12_2" function="internal">
        <lane id=":G12_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,958.40 1507.20,958.40"/>
    </edge>
    <edge id=":G12_3" function="internal">
        <lane id=":G12_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,958.40 1498.45,958.75 1499.85,959.59"/>
    </edge>
    <edge id=":G12_4" function="internal">
        <lane id=":G12_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,959.59 1500.20,959.80 1501.25,961.55 1501.60,964.00"/>
    </edge>
    <edge id=":G13_0" function="internal">
        <lane id=":G13_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1041.60 1504.75,1041.95 1503.00,1043.00 1501.95,1044.75 1501.60,1047.20"/>
    </edge>
    <edge id=":G13_1" function="internal">
        <lane id=":G13_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1041.60 1496.00,1041.60"/>
    </edge>
    <edge id=":G13_2" function="internal">
        <lane id=":G13_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1036.00 1501.60,1047.20"/>
    </edge>
    <edge id=":G13_3" function="internal">
        <lane id=":G13_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1036.00 1501.25,1038.45 1500.41,1039.85"/>
    </edge>
    <edge id=":G13_4" function="internal">
        <lane id=":G13_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1039.85 1500.20,1040.20 1498.45,1041.25 1496.00,1041.60"/>
    </edge>
    <edge id=":G14_0" function="internal">
        <lane id=":G14_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,1112.80 1501.95,1115.25 1503.00,1117.00 1504.75,1118.05 1507.20,1118.40"/>
    </edge>
    <edge id=":G14_1" function="internal">
        <lane id=":G14_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,1112.80 1501.60,1124.00"/>
    </edge>
    <edge id=":G14_2" function="internal">
        <lane id=":G14_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,1118.40 1507.20,1118.40"/>
    </edge>
    <edge id=":G14_3" function="internal">
        <lane id=":G14_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,1118.40 1498.45,1118.75 1499.85,1119.59"/>
    </edge>
    <edge id=":G14_4" function="internal">
        <lane id=":G14_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,1119.59 1500.20,1119.80 1501.25,1121.55 1501.60,1124.00"/>
    </edge>
    <edge id=":G15_0" function="internal">
        <lane id=":G15_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1201.60 1504.75,1201.95 1503.00,1203.00 1501.95,1204.75 1501.60,1207.20"/>
    </edge>
    <edge id=":G15_1" function="internal">
        <lane id=":G15_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1201.60 1496.00,1201.60"/>
    </edge>
    <edge id=":G15_2" function="internal">
        <lane id=":G15_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1196.00 1501.60,1207.20"/>
    </edge>
    <edge id=":G15_3" function="internal">
        <lane id=":G15_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1196.00 1501.25,1198.45 1500.41,1199.85"/>
    </edge>
    <edge id=":G15_4" function="internal">
        <lane id=":G15_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1199.85 1500.20,1200.20 1498.45,1201.25 1496.00,1201.60"/>
    </edge>
    <edge id=":G16_0" function="internal">
        <lane id=":G16_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,1272.80 1501.95,1275.25 1503.00,1277.00 1504.75,1278.05 1507.20,1278.40"/>
    </edge>
    <edge id=":G16_1" function="internal">
        <lane id=":G16_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,1272.80 1501.60,1284.00"/>
    </edge>
    <edge id=":G16_2" function="internal">
        <lane id=":G16_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,1278.40 1507.20,1278.40"/>
    </edge>
    <edge id=":G16_3" function="internal">
        <lane id=":G16_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,1278.40 1498.45,1278.75 1499.85,1279.59"/>
    </edge>
    <edge id=":G16_4" function="internal">
        <lane id=":G16_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,1279.59 1500.20,1279.80 1501.25,1281.55 1501.60,1284.00"/>
    </edge>
    <edge id=":G17_0" function="internal">
        <lane id=":G17_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1361.60 1504.75,1361.95 1503.00,1363.00 1501.95,1364.75 1501.60,1367.20"/>
    </edge>
    <edge id=":G17_1" function="internal">
        <lane id=":G17_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1361.60 1496.00,1361.60"/>
    </edge>
    <edge id=":G17_2" function="internal">
        <lane id=":G17_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1356.00 1501.60,1367.20"/>
    </edge>
    <edge id=":G17_3" function="internal">
        <lane id=":G17_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1356.00 1501.25,1358.45 1500.41,1359.85"/>
    </edge>
    <edge id=":G17_4" function="internal">
        <lane id=":G17_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1359.85 1500.20,1360.20 1498.45,1361.25 1496.00,1361.60"/>
    </edge>
    <edge id=":G18_0" function="internal">
        <lane id=":G18_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,1432.80 1501.95,1435.25 1503.00,1437.00 1504.75,1438.05 1507.20,1438.40"/>
    </edge>
    <edge id=":G18_1" function="internal">
        <lane id=":G18_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,1432.80 1501.60,1444.00"/>
    </edge>
    <edge id=":G18_2" function="internal">
        <lane id=":G18_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,1438.40 1507.20,1438.40"/>
    </edge>
    <edge id=":G18_3" function="internal">
        <lane id=":G18_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,1438.40 1498.45,1438.75 1499.85,1439.59"/>
    </edge>
    <edge id=":G18_4" function="internal">
        <lane id=":G18_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,1439.59 1500.20,1439.80 1501.25,1441.55 1501.60,1444.00"/>
    </edge>
    <edge id=":G19_0" function="internal">
        <lane id=":G19_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1521.60 1504.75,1521.95 1503.00,1523.00 1501.95,1524.75 1501.60,1527.20"/>
    </edge>
    <edge id=":G19_1" function="internal">
        <lane id=":G19_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1521.60 1496.00,1521.60"/>
    </edge>
    <edge id=":G19_2" function="internal">
        <lane id=":G19_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1516.00 1501.60,1527.20"/>
    </edge>
    <edge id=":G19_3" function="internal">
        <lane id=":G19_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1516.00 1501.25,1518.45 1500.41,1519.85"/>
    </edge>
    <edge id=":G19_4" function="internal">
        <lane id=":G19_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1519.85 1500.20,1520.20 1498.45,1521.25 1496.00,1521.60"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,152.80 1501.95,155.25 1503.00,157.00 1504.75,158.05 1507.20,158.40"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,152.80 1501.60,164.00"/>
    </edge>
    <edge id=":G2_2" function="internal">
        <lane id=":G2_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,158.40 1507.20,158.40"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,158.40 1498.45,158.75 1499.85,159.59"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,159.59 1500.20,159.80 1501.25,161.55 1501.60,164.00"/>
    </edge>
    <edge id=":G20_0" function="internal">
        <lane id=":G20_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1601.60 1504.75,1601.95 1503.00,1603.00 1501.95,1604.75 1501.60,1607.20"/>
    </edge>
    <edge id=":G20_1" function="internal">
        <lane id=":G20_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1601.60 1496.00,1601.60"/>
    </edge>
    <edge id=":G20_2" function="internal">
        <lane id=":G20_2_0" index="0" speed="6.51" length="9.03" shape="1501.60,1592.80 1501.95,1595.25 1503.00,1597.00 1504.75,1598.05 1507.20,1598.40"/>
    </edge>
    <edge id=":G20_3" function="internal">
        <lane id=":G20_3_0" index="0" speed="11.18" length="14.40" shape="1501.60,1592.80 1501.60,1607.20"/>
    </edge>
    <edge id=":G20_4" function="internal">
        <lane id=":G20_4_0" index="0" speed="7.33" length="11.73" shape="1501.60,1592.80 1501.25,1596.65 1500.20,1599.40 1498.45,1601.05 1496.00,1601.60"/>
    </edge>
    <edge id=":G20_5" function="internal">
        <lane id=":G20_5_0" index="0" speed="11.18" length="11.20" shape="1496.00,1598.40 1507.20,1598.40"/>
    </edge>
    <edge id=":G20_6" function="internal">
        <lane id=":G20_6_0" index="0" speed="7.33" length="2.51" shape="1496.00,1598.40 1498.45,1598.95"/>
    </edge>
    <edge id=":G20_7" function="internal">
        <lane id=":G20_7_0" index="0" speed="7.33" length="9.21" shape="1498.45,1598.95 1500.20,1600.60 1501.25,1603.35 1501.60,1607.20"/>
    </edge>
    <edge id=":G21_0" function="internal">
        <lane id=":G21_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1681.60 1504.75,1681.95 1503.00,1683.00 1501.95,1684.75 1501.60,1687.20"/>
    </edge>
    <edge id=":G21_1" function="internal">
        <lane id=":G21_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1681.60 1496.00,1681.60"/>
    </edge>
    <edge id=":G21_2" function="internal">
        <lane id=":G21_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1676.00 1501.60,1687.20"/>
    </edge>
    <edge id=":G21_3" function="internal">
        <lane id=":G21_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1676.00 1501.25,1678.45 1500.41,1679.85"/>
    </edge>
    <edge id=":G21_4" function="internal">
        <lane id=":G21_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1679.85 1500.20,1680.20 1498.45,1681.25 1496.00,1681.60"/>
    </edge>
    <edge id=":G22_0" function="internal">
        <lane id=":G22_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,1752.80 1501.95,1755.25 1503.00,1757.00 1504.75,1758.05 1507.20,1758.40"/>
    </edge>
    <edge id=":G22_1" function="internal">
        <lane id=":G22_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,1752.80 1501.60,1764.00"/>
    </edge>
    <edge id=":G22_2" function="internal">
        <lane id=":G22_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,1758.40 1507.20,1758.40"/>
    </edge>
    <edge id=":G22_3" function="internal">
        <lane id=":G22_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,1758.40 1498.45,1758.75 1499.85,1759.59"/>
    </edge>
    <edge id=":G22_4" function="internal">
        <lane id=":G22_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,1759.59 1500.20,1759.80 1501.25,1761.55 1501.60,1764.00"/>
    </edge>
    <edge id=":G23_0" function="internal">
        <lane id=":G23_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,1841.60 1504.75,1841.95 1503.00,1843.00 1501.95,1844.75 1501.60,1847.20"/>
    </edge>
    <edge id=":G23_1" function="internal">
        <lane id=":G23_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,1841.60 1496.00,1841.60"/>
    </edge>
    <edge id=":G23_2" function="internal">
        <lane id=":G23_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1836.00 1501.60,1847.20"/>
    </edge>
    <edge id=":G23_3" function="internal">
        <lane id=":G23_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1836.00 1501.25,1838.45 1500.41,1839.85"/>
    </edge>
    <edge id=":G23_4" function="internal">
        <lane id=":G23_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1839.85 1500.20,1840.20 1498.45,1841.25 1496.00,1841.60"/>
    </edge>
    <edge id=":G24_0" function="internal">
        <lane id=":G24_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,1912.80 1501.95,1915.25 1503.00,1917.00 1504.75,1918.05 1507.20,1918.40"/>
    </edge>
    <edge id=":G24_1" function="internal">
        <lane id=":G24_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,1912.80 1501.60,1924.00"/>
    </edge>
    <edge id=":G24_2" function="internal">
        <lane id=":G24_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,1918.40 1507.20,1918.40"/>
    </edge>
    <edge id=":G24_3" function="internal">
        <lane id=":G24_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,1918.40 1498.45,1918.75 1499.85,1919.59"/>
    </edge>
    <edge id=":G24_4" function="internal">
        <lane id=":G24_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,1919.59 1500.20,1919.80 1501.25,1921.55 1501.60,1924.00"/>
    </edge>
    <edge id=":G25_0" function="internal">
        <lane id=":G25_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,2001.60 1504.75,2001.95 1503.00,2003.00 1501.95,2004.75 1501.60,2007.20"/>
    </edge>
    <edge id=":G25_1" function="internal">
        <lane id=":G25_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,2001.60 1496.00,2001.60"/>
    </edge>
    <edge id=":G25_2" function="internal">
        <lane id=":G25_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,1996.00 1501.60,2007.20"/>
    </edge>
    <edge id=":G25_3" function="internal">
        <lane id=":G25_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,1996.00 1501.25,1998.45 1500.41,1999.85"/>
    </edge>
    <edge id=":G25_4" function="internal">
        <lane id=":G25_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,1999.85 1500.20,2000.20 1498.45,2001.25 1496.00,2001.60"/>
    </edge>
    <edge id=":G26_0" function="internal">
        <lane id=":G26_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,2072.80 1501.95,2075.25 1503.00,2077.00 1504.75,2078.05 1507.20,2078.40"/>
    </edge>
    <edge id=":G26_1" function="internal">
        <lane id=":G26_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,2072.80 1501.60,2084.00"/>
    </edge>
    <edge id=":G26_2" function="internal">
        <lane id=":G26_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,2078.40 1507.20,2078.40"/>
    </edge>
    <edge id=":G26_3" function="internal">
        <lane id=":G26_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,2078.40 1498.45,2078.75 1499.85,2079.59"/>
    </edge>
    <edge id=":G26_4" function="internal">
        <lane id=":G26_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,2079.59 1500.20,2079.80 1501.25,2081.55 1501.60,2084.00"/>
    </edge>
    <edge id=":G27_0" function="internal">
        <lane id=":G27_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,2161.60 1504.75,2161.95 1503.00,2163.00 1501.95,2164.75 1501.60,2167.20"/>
    </edge>
    <edge id=":G27_1" function="internal">
        <lane id=":G27_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,2161.60 1496.00,2161.60"/>
    </edge>
    <edge id=":G27_2" function="internal">
        <lane id=":G27_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,2156.00 1501.60,2167.20"/>
    </edge>
    <edge id=":G27_3" function="internal">
        <lane id=":G27_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,2156.00 1501.25,2158.45 1500.41,2159.85"/>
    </edge>
    <edge id=":G27_4" function="internal">
        <lane id=":G27_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,2159.85 1500.20,2160.20 1498.45,2161.25 1496.00,2161.60"/>
    </edge>
    <edge id=":G28_0" function="internal">
        <lane id=":G28_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,2232.80 1501.95,2235.25 1503.00,2237.00 1504.75,2238.05 1507.20,2238.40"/>
    </edge>
    <edge id=":G28_1" function="internal">
        <lane id=":G28_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,2232.80 1501.60,2244.00"/>
    </edge>
    <edge id=":G28_2" function="internal">
        <lane id=":G28_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,2238.40 1507.20,2238.40"/>
    </edge>
    <edge id=":G28_3" function="internal">
        <lane id=":G28_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,2238.40 1498.45,2238.75 1499.85,2239.59"/>
    </edge>
    <edge id=":G28_4" function="internal">
        <lane id=":G28_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,2239.59 1500.20,2239.80 1501.25,2241.55 1501.60,2244.00"/>
    </edge>
    <edge id=":G29_0" function="internal">
        <lane id=":G29_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,2321.60 1504.75,2321.95 1503.00,2323.00 1501.95,2324.75 1501.60,2327.20"/>
    </edge>
    <edge id=":G29_1" function="internal">
        <lane id=":G29_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,2321.60 1496.00,2321.60"/>
    </edge>
    <edge id=":G29_2" function="internal">
        <lane id=":G29_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,2316.00 1501.60,2327.20"/>
    </edge>
    <edge id=":G29_3" function="internal">
        <lane id=":G29_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,2316.00 1501.25,2318.45 1500.41,2319.85"/>
    </edge>
    <edge id=":G29_4" function="internal">
        <lane id=":G29_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,2319.85 1500.20,2320.20 1498.45,2321.25 1496.00,2321.60"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,241.60 1504.75,241.95 1503.00,243.00 1501.95,244.75 1501.60,247.20"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,241.60 1496.00,241.60"/>
    </edge>
    <edge id=":G3_2" function="internal">
        <lane id=":G3_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,236.00 1501.60,247.20"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,236.00 1501.25,238.45 1500.41,239.85"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,239.85 1500.20,240.20 1498.45,241.25 1496.00,241.60"/>
    </edge>
    <edge id=":G30_0" function="internal">
        <lane id=":G30_0_0" index="0" speed="11.18" length="11.20" shape="1507.20,2401.60 1496.00,2401.60"/>
    </edge>
    <edge id=":G30_1" function="internal">
        <lane id=":G30_1_0" index="0" speed="6.51" length="9.03" shape="1501.60,2392.80 1501.95,2395.25 1503.00,2397.00 1504.75,2398.05 1507.20,2398.40"/>
    </edge>
    <edge id=":G30_2" function="internal">
        <lane id=":G30_2_0" index="0" speed="7.33" length="11.73" shape="1501.60,2392.80 1501.25,2396.65 1500.20,2399.40 1498.45,2401.05 1496.00,2401.60"/>
    </edge>
    <edge id=":G30_3" function="internal">
        <lane id=":G30_3_0" index="0" speed="11.18" length="11.20" shape="1496.00,2398.40 1507.20,2398.40"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,312.80 1501.95,315.25 1503.00,317.00 1504.75,318.05 1507.20,318.40"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,312.80 1501.60,324.00"/>
    </edge>
    <edge id=":G4_2" function="internal">
        <lane id=":G4_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,318.40 1507.20,318.40"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,318.40 1498.45,318.75 1499.85,319.59"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,319.59 1500.20,319.80 1501.25,321.55 1501.60,324.00"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,401.60 1504.75,401.95 1503.00,403.00 1501.95,404.75 1501.60,407.20"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,401.60 1496.00,401.60"/>
    </edge>
    <edge id=":G5_2" function="internal">
        <lane id=":G5_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,396.00 1501.60,407.20"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,396.00 1501.25,398.45 1500.41,399.85"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,399.85 1500.20,400.20 1498.45,401.25 1496.00,401.60"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,472.80 1501.95,475.25 1503.00,477.00 1504.75,478.05 1507.20,478.40"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,472.80 1501.60,484.00"/>
    </edge>
    <edge id=":G6_2" function="internal">
        <lane id=":G6_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,478.40 1507.20,478.40"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,478.40 1498.45,478.75 1499.85,479.59"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,479.59 1500.20,479.80 1501.25,481.55 1501.60,484.00"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,561.60 1504.75,561.95 1503.00,563.00 1501.95,564.75 1501.60,567.20"/>
    </edge>
    <edge id=":G7_1" function="internal">
        <lane id=":G7_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,561.60 1496.00,561.60"/>
    </edge>
    <edge id=":G7_2" function="internal">
        <lane id=":G7_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,556.00 1501.60,567.20"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,556.00 1501.25,558.45 1500.41,559.85"/>
    </edge>
    <edge id=":G7_4" function="internal">
        <lane id=":G7_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,559.85 1500.20,560.20 1498.45,561.25 1496.00,561.60"/>
    </edge>
    <edge id=":G8_0" function="internal">
        <lane id=":G8_0_0" index="0" speed="6.51" length="9.03" shape="1501.60,632.80 1501.95,635.25 1503.00,637.00 1504.75,638.05 1507.20,638.40"/>
    </edge>
    <edge id=":G8_1" function="internal">
        <lane id=":G8_1_0" index="0" speed="11.18" length="11.20" shape="1501.60,632.80 1501.60,644.00"/>
    </edge>
    <edge id=":G8_2" function="internal">
        <lane id=":G8_2_0" index="0" speed="11.18" length="11.20" shape="1496.00,638.40 1507.20,638.40"/>
    </edge>
    <edge id=":G8_3" function="internal">
        <lane id=":G8_3_0" index="0" speed="6.51" length="4.11" shape="1496.00,638.40 1498.45,638.75 1499.85,639.59"/>
    </edge>
    <edge id=":G8_4" function="internal">
        <lane id=":G8_4_0" index="0" speed="6.51" length="4.93" shape="1499.85,639.59 1500.20,639.80 1501.25,641.55 1501.60,644.00"/>
    </edge>
    <edge id=":G9_0" function="internal">
        <lane id=":G9_0_0" index="0" speed="6.51" length="9.03" shape="1507.20,721.60 1504.75,721.95 1503.00,723.00 1501.95,724.75 1501.60,727.20"/>
    </edge>
    <edge id=":G9_1" function="internal">
        <lane id=":G9_1_0" index="0" speed="11.18" length="11.20" shape="1507.20,721.60 1496.00,721.60"/>
    </edge>
    <edge id=":G9_2" function="internal">
        <lane id=":G9_2_0" index="0" speed="11.18" length="11.20" shape="1501.60,716.00 1501.60,727.20"/>
    </edge>
    <edge id=":G9_3" function="internal">
        <lane id=":G9_3_0" index="0" speed="6.51" length="4.11" shape="1501.60,716.00 1501.25,718.45 1500.41,719.85"/>
    </edge>
    <edge id=":G9_4" function="internal">
        <lane id=":G9_4_0" index="0" speed="6.51" length="4.93" shape="1500.41,719.85 1500.20,720.20 1498.45,721.25 1496.00,721.60"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,7.20 1748.05,4.75 1747.00,3.00 1745.25,1.95 1742.80,1.60"/>
    </edge>
    <edge id=":H0_1" function="internal">
        <lane id=":H0_1_0" index="0" speed="7.33" length="7.39" shape="1748.40,7.20 1748.75,3.35 1749.80,0.60 1750.22,0.20"/>
    </edge>
    <edge id=":H0_3" function="internal">
        <lane id=":H0_3_0" index="0" speed="7.33" length="4.34" shape="1750.22,0.20 1751.55,-1.05 1754.00,-1.60"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="11.18" length="11.20" shape="1742.80,-1.60 1754.00,-1.60"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,87.20 1748.05,84.75 1747.00,83.00 1745.25,81.95 1742.80,81.60"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,87.20 1748.40,76.00"/>
    </edge>
    <edge id=":H1_2" function="internal">
        <lane id=":H1_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,81.60 1742.80,81.60"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,81.60 1751.55,81.25 1750.15,80.41"/>
    </edge>
    <edge id=":H1_4" function="internal">
        <lane id=":H1_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,80.41 1749.80,80.20 1748.75,78.45 1748.40,76.00"/>
    </edge>
    <edge id=":H10_0" function="internal">
        <lane id=":H10_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,807.20 1748.05,804.75 1747.00,803.00 1745.25,801.95 1742.80,801.60"/>
    </edge>
    <edge id=":H10_1" function="internal">
        <lane id=":H10_1_0" index="0" speed="11.18" length="14.40" shape="1748.40,807.20 1748.40,792.80"/>
    </edge>
    <edge id=":H10_2" function="internal">
        <lane id=":H10_2_0" index="0" speed="7.33" length="11.73" shape="1748.40,807.20 1748.75,803.35 1749.80,800.60 1751.55,798.95 1754.00,798.40"/>
    </edge>
    <edge id=":H10_3" function="internal">
        <lane id=":H10_3_0" index="0" speed="11.18" length="11.20" shape="1754.00,801.60 1742.80,801.60"/>
    </edge>
    <edge id=":H10_4" function="internal">
        <lane id=":H10_4_0" index="0" speed="7.33" length="2.51" shape="1754.00,801.60 1751.55,801.05"/>
    </edge>
    <edge id=":H10_7" function="internal">
        <lane id=":H10_7_0" index="0" speed="7.33" length="9.21" shape="1751.55,801.05 1749.80,799.40 1748.75,796.65 1748.40,792.80"/>
    </edge>
    <edge id=":H10_5" function="internal">
        <lane id=":H10_5_0" index="0" speed="6.51" length="9.03" shape="1742.80,798.40 1745.25,798.05 1747.00,797.00 1748.05,795.25 1748.40,792.80"/>
    </edge>
    <edge id=":H10_6" function="internal">
        <lane id=":H10_6_0" index="0" speed="11.18" length="11.20" shape="1742.80,798.40 1754.00,798.40"/>
    </edge>
    <edge id=":H11_0" function="internal">
        <lane id=":H11_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,887.20 1748.05,884.75 1747.00,883.00 1745.25,881.95 1742.80,881.60"/>
    </edge>
    <edge id=":H11_1" function="internal">
        <lane id=":H11_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,887.20 1748.40,876.00"/>
    </edge>
    <edge id=":H11_2" function="internal">
        <lane id=":H11_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,881.60 1742.80,881.60"/>
    </edge>
    <edge id=":H11_3" function="internal">
        <lane id=":H11_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,881.60 1751.55,881.25 1750.15,880.41"/>
    </edge>
    <edge id=":H11_4" function="internal">
        <lane id=":H11_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,880.41 1749.80,880.20 1748.75,878.45 1748.40,876.00"/>
    </edge>
    <edge id=":H12_0" function="internal">
        <lane id=":H12_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,964.00 1748.40,952.80"/>
    </edge>
    <edge id=":H12_1" function="internal">
        <lane id=":H12_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,964.00 1748.75,961.55 1749.59,960.15"/>
    </edge>
    <edge id=":H12_4" function="internal">
        <lane id=":H12_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,960.15 1749.80,959.80 1751.55,958.75 1754.00,958.40"/>
    </edge>
    <edge id=":H12_2" function="internal">
        <lane id=":H12_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,958.40 1745.25,958.05 1747.00,957.00 1748.05,955.25 1748.40,952.80"/>
    </edge>
    <edge id=":H12_3" function="internal">
        <lane id=":H12_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,958.40 1754.00,958.40"/>
    </edge>
    <edge id=":H13_0" function="internal">
        <lane id=":H13_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1047.20 1748.05,1044.75 1747.00,1043.00 1745.25,1041.95 1742.80,1041.60"/>
    </edge>
    <edge id=":H13_1" function="internal">
        <lane id=":H13_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1047.20 1748.40,1036.00"/>
    </edge>
    <edge id=":H13_2" function="internal">
        <lane id=":H13_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1041.60 1742.80,1041.60"/>
    </edge>
    <edge id=":H13_3" function="internal">
        <lane id=":H13_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1041.60 1751.55,1041.25 1750.15,1040.41"/>
    </edge>
    <edge id=":H13_4" function="internal">
        <lane id=":H13_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1040.41 1749.80,1040.20 1748.75,1038.45 1748.40,1036.00"/>
    </edge>
    <edge id=":H14_0" function="internal">
        <lane id=":H14_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,1124.00 1748.40,1112.80"/>
    </edge>
    <edge id=":H14_1" function="internal">
        <lane id=":H14_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,1124.00 1748.75,1121.55 1749.59,1120.15"/>
    </edge>
    <edge id=":H14_4" function="internal">
        <lane id=":H14_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,1120.15 1749.80,1119.80 1751.55,1118.75 1754.00,1118.40"/>
    </edge>
    <edge id=":H14_2" function="internal">
        <lane id=":H14_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,1118.40 1745.25,1118.05 1747.00,1117.00 1748.05,1115.25 1748.40,1112.80"/>
    </edge>
    <edge id=":H14_3" function="internal">
        <lane id=":H14_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,1118.40 1754.00,1118.40"/>
    </edge>
    <edge id=":H15_0" function="internal">
        <lane id=":H15_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1207.20 1748.05,1204.75 1747.00,1203.00 1745.25,1201.95 1742.80,1201.60"/>
    </edge>
    <edge id=":H15_1" function="internal">
        <lane id=":H15_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1207.20 1748.40,1196.00"/>
    </edge>
    <edge id=":H15_2" function="internal">
        <lane id=":H15_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1201.60 1742.80,1201.60"/>
    </edge>
    <edge id=":H15_3" function="internal">
        <lane id=":H15_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1201.60 1751.55,1201.25 1750.15,1200.41"/>
    </edge>
    <edge id=":H15_4" function="internal">
        <lane id=":H15_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1200.41 1749.80,1200.20 1748.75,1198.45 1748.40,1196.00"/>
    </edge>
    <edge id=":H16_0" function="internal">
        <lane id=":H16_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,1284.00 1748.40,1272.80"/>
    </edge>
    <edge id=":H16_1" function="internal">
        <lane id=":H16_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,1284.00 1748.75,1281.55 1749.59,1280.15"/>
    </edge>
    <edge id=":H16_4" function="internal">
        <lane id=":H16_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,1280.15 1749.80,1279.80 1751.55,1278.75 1754.00,1278.40"/>
    </edge>
    <edge id=":H16_2" function="internal">
        <lane id=":H16_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,1278.40 1745.25,1278.05 1747.00,1277.00 1748.05,1275.25 1748.40,1272.80"/>
    </edge>
    <edge id=":H16_3" function="internal">
        <lane id=":H16_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,1278.40 1754.00,1278.40"/>
    </edge>
    <edge id=":H17_0" function="internal">
        <lane id=":H17_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1367.20 1748.05,1364.75 1747.00,1363.00 1745.25,1361.95 1742.80,1361.60"/>
    </edge>
    <edge id=":H17_1" function="internal">
        <lane id=":H17_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1367.20 1748.40,1356.00"/>
    </edge>
    <edge id=":H17_2" function="internal">
        <lane id=":H17_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1361.60 1742.80,1361.60"/>
    </edge>
    <edge id=":H17_3" function="internal">
        <lane id=":H17_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1361.60 1751.55,1361.25 1750.15,1360.41"/>
    </edge>
    <edge id=":H17_4" function="internal">
        <lane id=":H17_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1360.41 1749.80,1360.20 1748.75,1358.45 1748.40,1356.00"/>
    </edge>
    <edge id=":H18_0" function="internal">
        <lane id=":H18_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,1444.00 1748.40,1432.80"/>
    </edge>
    <edge id=":H18_1" function="internal">
        <lane id=":H18_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,1444.00 1748.75,1441.55 1749.59,1440.15"/>
    </edge>
    <edge id=":H18_4" function="internal">
        <lane id=":H18_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,1440.15 1749.80,1439.80 1751.55,1438.75 1754.00,1438.40"/>
    </edge>
    <edge id=":H18_2" function="internal">
        <lane id=":H18_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,1438.40 1745.25,1438.05 1747.00,1437.00 1748.05,1435.25 1748.40,1432.80"/>
    </edge>
    <edge id=":H18_3" function="internal">
        <lane id=":H18_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,1438.40 1754.00,1438.40"/>
    </edge>
    <edge id=":H19_0" function="internal">
        <lane id=":H19_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1527.20 1748.05,1524.75 1747.00,1523.00 1745.25,1521.95 1742.80,1521.60"/>
    </edge>
    <edge id=":H19_1" function="internal">
        <lane id=":H19_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1527.20 1748.40,1516.00"/>
    </edge>
    <edge id=":H19_2" function="internal">
        <lane id=":H19_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1521.60 1742.80,1521.60"/>
    </edge>
    <edge id=":H19_3" function="internal">
        <lane id=":H19_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1521.60 1751.55,1521.25 1750.15,1520.41"/>
    </edge>
    <edge id=":H19_4" function="internal">
        <lane id=":H19_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1520.41 1749.80,1520.20 1748.75,1518.45 1748.40,1516.00"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,164.00 1748.40,152.80"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,164.00 1748.75,161.55 1749.59,160.15"/>
    </edge>
    <edge id=":H2_4" function="internal">
        <lane id=":H2_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,160.15 1749.80,159.80 1751.55,158.75 1754.00,158.40"/>
    </edge>
    <edge id=":H2_2" function="internal">
        <lane id=":H2_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,158.40 1745.25,158.05 1747.00,157.00 1748.05,155.25 1748.40,152.80"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,158.40 1754.00,158.40"/>
    </edge>
    <edge id=":H20_0" function="internal">
        <lane id=":H20_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1607.20 1748.05,1604.75 1747.00,1603.00 1745.25,1601.95 1742.80,1601.60"/>
    </edge>
    <edge id=":H20_1" function="internal">
        <lane id=":H20_1_0" index="0" speed="11.18" length="14.40" shape="1748.40,1607.20 1748.40,1592.80"/>
    </edge>
    <edge id=":H20_2" function="internal">
        <lane id=":H20_2_0" index="0" speed="7.33" length="11.73" shape="1748.40,1607.20 1748.75,1603.35 1749.80,1600.60 1751.55,1598.95 1754.00,1598.40"/>
    </edge>
    <edge id=":H20_3" function="internal">
        <lane id=":H20_3_0" index="0" speed="11.18" length="11.20" shape="1754.00,1601.60 1742.80,1601.60"/>
    </edge>
    <edge id=":H20_4" function="internal">
        <lane id=":H20_4_0" index="0" speed="7.33" length="2.51" shape="1754.00,1601.60 1751.55,1601.05"/>
    </edge>
    <edge id=":H20_7" function="internal">
        <lane id=":H20_7_0" index="0" speed="7.33" length="9.21" shape="1751.55,1601.05 1749.80,1599.40 1748.75,1596.65 1748.40,1592.80"/>
    </edge>
    <edge id=":H20_5" function="internal">
        <lane id=":H20_5_0" index="0" speed="6.51" length="9.03" shape="1742.80,1598.40 1745.25,1598.05 1747.00,1597.00 1748.05,1595.25 1748.40,1592.80"/>
    </edge>
    <edge id=":H20_6" function="internal">
        <lane id=":H20_6_0" index="0" speed="11.18" length="11.20" shape="1742.80,1598.40 1754.00,1598.40"/>
    </edge>
    <edge id=":H21_0" function="internal">
        <lane id=":H21_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1687.20 1748.05,1684.75 1747.00,1683.00 1745.25,1681.95 1742.80,1681.60"/>
    </edge>
    <edge id=":H21_1" function="internal">
        <lane id=":H21_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1687.20 1748.40,1676.00"/>
    </edge>
    <edge id=":H21_2" function="internal">
        <lane id=":H21_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1681.60 1742.80,1681.60"/>
    </edge>
    <edge id=":H21_3" function="internal">
        <lane id=":H21_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1681.60 1751.55,1681.25 1750.15,1680.41"/>
    </edge>
    <edge id=":H21_4" function="internal">
        <lane id=":H21_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1680.41 1749.80,1680.20 1748.75,1678.45 1748.40,1676.00"/>
    </edge>
    <edge id=":H22_0" function="internal">
        <lane id=":H22_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,1764.00 1748.40,1752.80"/>
    </edge>
    <edge id=":H22_1" function="internal">
        <lane id=":H22_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,1764.00 1748.75,1761.55 1749.59,1760.15"/>
    </edge>
    <edge id=":H22_4" function="internal">
        <lane id=":H22_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,1760.15 1749.80,1759.80 1751.55,1758.75 1754.00,1758.40"/>
    </edge>
    <edge id=":H22_2" function="internal">
        <lane id=":H22_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,1758.40 1745.25,1758.05 1747.00,1757.00 1748.05,1755.25 1748.40,1752.80"/>
    </edge>
    <edge id=":H22_3" function="internal">
        <lane id=":H22_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,1758.40 1754.00,1758.40"/>
    </edge>
    <edge id=":H23_0" function="internal">
        <lane id=":H23_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1847.20 1748.05,1844.75 1747.00,1843.00 1745.25,1841.95 1742.80,1841.60"/>
    </edge>
    <edge id=":H23_1" function="internal">
        <lane id=":H23_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,1847.20 1748.40,1836.00"/>
    </edge>
    <edge id=":H23_2" function="internal">
        <lane id=":H23_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,1841.60 1742.80,1841.60"/>
    </edge>
    <edge id=":H23_3" function="internal">
        <lane id=":H23_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,1841.60 1751.55,1841.25 1750.15,1840.41"/>
    </edge>
    <edge id=":H23_4" function="internal">
        <lane id=":H23_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,1840.41 1749.80,1840.20 1748.75,1838.45 1748.40,1836.00"/>
    </edge>
    <edge id=":H24_0" function="internal">
        <lane id=":H24_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,1924.00 1748.40,1912.80"/>
    </edge>
    <edge id=":H24_1" function="internal">
        <lane id=":H24_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,1924.00 1748.75,1921.55 1749.59,1920.15"/>
    </edge>
    <edge id=":H24_4" function="internal">
        <lane id=":H24_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,1920.15 1749.80,1919.80 1751.55,1918.75 1754.00,1918.40"/>
    </edge>
    <edge id=":H24_2" function="internal">
        <lane id=":H24_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,1918.40 1745.25,1918.05 1747.00,1917.00 1748.05,1915.25 1748.40,1912.80"/>
    </edge>
    <edge id=":H24_3" function="internal">
        <lane id=":H24_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,1918.40 1754.00,1918.40"/>
    </edge>
    <edge id=":H25_0" function="internal">
        <lane id=":H25_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2007.20 1748.05,2004.75 1747.00,2003.00 1745.25,2001.95 1742.80,2001.60"/>
    </edge>
    <edge id=":H25_1" function="internal">
        <lane id=":H25_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,2007.20 1748.40,1996.00"/>
    </edge>
    <edge id=":H25_2" function="internal">
        <lane id=":H25_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,2001.60 1742.80,2001.60"/>
    </edge>
    <edge id=":H25_3" function="internal">
        <lane id=":H25_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,2001.60 1751.55,2001.25 1750.15,2000.41"/>
    </edge>
    <edge id=":H25_4" function="internal">
        <lane id=":H25_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,2000.41 1749.80,2000.20 1748.75,1998.45 1748.40,1996.00"/>
    </edge>
    <edge id=":H26_0" function="internal">
        <lane id=":H26_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,2084.00 1748.40,2072.80"/>
    </edge>
    <edge id=":H26_1" function="internal">
        <lane id=":H26_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,2084.00 1748.75,2081.55 1749.59,2080.15"/>
    </edge>
    <edge id=":H26_4" function="internal">
        <lane id=":H26_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,2080.15 1749.80,2079.80 1751.55,2078.75 1754.00,2078.40"/>
    </edge>
    <edge id=":H26_2" function="internal">
        <lane id=":H26_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,2078.40 1745.25,2078.05 1747.00,2077.00 1748.05,2075.25 1748.40,2072.80"/>
    </edge>
    <edge id=":H26_3" function="internal">
        <lane id=":H26_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,2078.40 1754.00,2078.40"/>
    </edge>
    <edge id=":H27_0" function="internal">
        <lane id=":H27_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2167.20 1748.05,2164.75 1747.00,2163.00 1745.25,2161.95 1742.80,2161.60"/>
    </edge>
    <edge id=":H27_1" function="internal">
        <lane id=":H27_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,2167.20 1748.40,2156.00"/>
    </edge>
    <edge id=":H27_2" function="internal">
        <lane id=":H27_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,2161.60 1742.80,2161.60"/>
    </edge>
    <edge id=":H27_3" function="internal">
        <lane id=":H27_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,2161.60 1751.55,2161.25 1750.15,2160.41"/>
    </edge>
    <edge id=":H27_4" function="internal">
        <lane id=":H27_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,2160.41 1749.80,2160.20 1748.75,2158.45 1748.40,2156.00"/>
    </edge>
    <edge id=":H28_0" function="internal">
        <lane id=":H28_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,2244.00 1748.40,2232.80"/>
    </edge>
    <edge id=":H28_1" function="internal">
        <lane id=":H28_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,2244.00 1748.75,2241.55 1749.59,2240.15"/>
    </edge>
    <edge id=":H28_4" function="internal">
        <lane id=":H28_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,2240.15 1749.80,2239.80 1751.55,2238.75 1754.00,2238.40"/>
    </edge>
    <edge id=":H28_2" function="internal">
        <lane id=":H28_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,2238.40 1745.25,2238.05 1747.00,2237.00 1748.05,2235.25 1748.40,2232.80"/>
    </edge>
    <edge id=":H28_3" function="internal">
        <lane id=":H28_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,2238.40 1754.00,2238.40"/>
    </edge>
    <edge id=":H29_0" function="internal">
        <lane id=":H29_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2327.20 1748.05,2324.75 1747.00,2323.00 1745.25,2321.95 1742.80,2321.60"/>
    </edge>
    <edge id=":H29_1" function="internal">
        <lane id=":H29_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,2327.20 1748.40,2316.00"/>
    </edge>
    <edge id=":H29_2" function="internal">
        <lane id=":H29_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,2321.60 1742.80,2321.60"/>
    </edge>
    <edge id=":H29_3" function="internal">
        <lane id=":H29_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,2321.60 1751.55,2321.25 1750.15,2320.41"/>
    </edge>
    <edge id=":H29_4" function="internal">
        <lane id=":H29_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,2320.41 1749.80,2320.20 1748.75,2318.45 1748.40,2316.00"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,247.20 1748.05,244.75 1747.00,243.00 1745.25,241.95 1742.80,241.60"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,247.20 1748.40,236.00"/>
    </edge>
    <edge id=":H3_2" function="internal">
        <lane id=":H3_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,241.60 1742.80,241.60"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,241.60 1751.55,241.25 1750.15,240.41"/>
    </edge>
    <edge id=":H3_4" function="internal">
        <lane id=":H3_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,240.41 1749.80,240.20 1748.75,238.45 1748.40,236.00"/>
    </edge>
    <edge id=":H30_0" function="internal">
        <lane id=":H30_0_0" index="0" speed="11.18" length="11.20" shape="1754.00,2401.60 1742.80,2401.60"/>
    </edge>
    <edge id=":H30_1" function="internal">
        <lane id=":H30_1_0" index="0" speed="7.33" length="7.46" shape="1754.00,2401.60 1751.55,2401.05 1749.80,2399.40 1748.89,2397.02"/>
    </edge>
    <edge id=":H30_3" function="internal">
        <lane id=":H30_3_0" index="0" speed="7.33" length="4.26" shape="1748.89,2397.02 1748.75,2396.65 1748.40,2392.80"/>
    </edge>
    <edge id=":H30_2" function="internal">
        <lane id=":H30_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,2398.40 1745.25,2398.05 1747.00,2397.00 1748.05,2395.25 1748.40,2392.80"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,324.00 1748.40,312.80"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,324.00 1748.75,321.55 1749.59,320.15"/>
    </edge>
    <edge id=":H4_4" function="internal">
        <lane id=":H4_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,320.15 1749.80,319.80 1751.55,318.75 1754.00,318.40"/>
    </edge>
    <edge id=":H4_2" function="internal">
        <lane id=":H4_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,318.40 1745.25,318.05 1747.00,317.00 1748.05,315.25 1748.40,312.80"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,318.40 1754.00,318.40"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,407.20 1748.05,404.75 1747.00,403.00 1745.25,401.95 1742.80,401.60"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,407.20 1748.40,396.00"/>
    </edge>
    <edge id=":H5_2" function="internal">
        <lane id=":H5_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,401.60 1742.80,401.60"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,401.60 1751.55,401.25 1750.15,400.41"/>
    </edge>
    <edge id=":H5_4" function="internal">
        <lane id=":H5_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,400.41 1749.80,400.20 1748.75,398.45 1748.40,396.00"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,484.00 1748.40,472.80"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,484.00 1748.75,481.55 1749.59,480.15"/>
    </edge>
    <edge id=":H6_4" function="internal">
        <lane id=":H6_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,480.15 1749.80,479.80 1751.55,478.75 1754.00,478.40"/>
    </edge>
    <edge id=":H6_2" function="internal">
        <lane id=":H6_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,478.40 1745.25,478.05 1747.00,477.00 1748.05,475.25 1748.40,472.80"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,478.40 1754.00,478.40"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,567.20 1748.05,564.75 1747.00,563.00 1745.25,561.95 1742.80,561.60"/>
    </edge>
    <edge id=":H7_1" function="internal">
        <lane id=":H7_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,567.20 1748.40,556.00"/>
    </edge>
    <edge id=":H7_2" function="internal">
        <lane id=":H7_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,561.60 1742.80,561.60"/>
    </edge>
    <edge id=":H7_3" function="internal">
        <lane id=":H7_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,561.60 1751.55,561.25 1750.15,560.41"/>
    </edge>
    <edge id=":H7_4" function="internal">
        <lane id=":H7_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,560.41 1749.80,560.20 1748.75,558.45 1748.40,556.00"/>
    </edge>
    <edge id=":H8_0" function="internal">
        <lane id=":H8_0_0" index="0" speed="11.18" length="11.20" shape="1748.40,644.00 1748.40,632.80"/>
    </edge>
    <edge id=":H8_1" function="internal">
        <lane id=":H8_1_0" index="0" speed="6.51" length="4.11" shape="1748.40,644.00 1748.75,641.55 1749.59,640.15"/>
    </edge>
    <edge id=":H8_4" function="internal">
        <lane id=":H8_4_0" index="0" speed="6.51" length="4.93" shape="1749.59,640.15 1749.80,639.80 1751.55,638.75 1754.00,638.40"/>
    </edge>
    <edge id=":H8_2" function="internal">
        <lane id=":H8_2_0" index="0" speed="6.51" length="9.03" shape="1742.80,638.40 1745.25,638.05 1747.00,637.00 1748.05,635.25 1748.40,632.80"/>
    </edge>
    <edge id=":H8_3" function="internal">
        <lane id=":H8_3_0" index="0" speed="11.18" length="11.20" shape="1742.80,638.40 1754.00,638.40"/>
    </edge>
    <edge id=":H9_0" function="internal">
        <lane id=":H9_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,727.20 1748.05,724.75 1747.00,723.00 1745.25,721.95 1742.80,721.60"/>
    </edge>
    <edge id=":H9_1" function="internal">
        <lane id=":H9_1_0" index="0" speed="11.18" length="11.20" shape="1748.40,727.20 1748.40,716.00"/>
    </edge>
    <edge id=":H9_2" function="internal">
        <lane id=":H9_2_0" index="0" speed="11.18" length="11.20" shape="1754.00,721.60 1742.80,721.60"/>
    </edge>
    <edge id=":H9_3" function="internal">
        <lane id=":H9_3_0" index="0" speed="6.51" length="4.11" shape="1754.00,721.60 1751.55,721.25 1750.15,720.41"/>
    </edge>
    <edge id=":H9_4" function="internal">
        <lane id=":H9_4_0" index="0" speed="6.51" length="4.93" shape="1750.15,720.41 1749.80,720.20 1748.75,718.45 1748.40,716.00"/>
    </edge>
    <edge id=":I0_0" function="internal">
        <lane id=":I0_0_0" index="0" speed="3.90" length="2.58" shape="2000.00,-1.60 2000.70,-1.50 2001.20,-1.20 2001.50,-0.70 2001.60,0.00"/>
    </edge>
    <edge id=":I1_0" function="internal">
        <lane id=":I1_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,76.00 2001.60,87.20"/>
    </edge>
    <edge id=":I1_1" function="internal">
        <lane id=":I1_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,76.00 2001.25,78.45 2000.20,80.20 1998.45,81.25 1996.00,81.60"/>
    </edge>
    <edge id=":I10_0" function="internal">
        <lane id=":I10_0_0" index="0" speed="11.18" length="9.40" shape="2001.60,795.30 2001.60,804.70"/>
    </edge>
    <edge id=":I10_1" function="internal">
        <lane id=":I10_1_0" index="0" speed="6.08" length="7.76" shape="2001.60,795.30 2001.41,798.06 2000.82,800.02 1999.86,801.21 1998.50,801.60"/>
    </edge>
    <edge id=":I10_2" function="internal">
        <lane id=":I10_2_0" index="0" speed="6.08" length="0.95" shape="1998.50,798.40 1999.41,798.67"/>
    </edge>
    <edge id=":I10_3" function="internal">
        <lane id=":I10_3_0" index="0" speed="6.08" length="6.80" shape="1999.41,798.67 1999.86,798.79 2000.82,799.97 2001.41,801.94 2001.60,804.70"/>
    </edge>
    <edge id=":I11_0" function="internal">
        <lane id=":I11_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,876.00 2001.60,887.20"/>
    </edge>
    <edge id=":I11_1" function="internal">
        <lane id=":I11_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,876.00 2001.25,878.45 2000.20,880.20 1998.45,881.25 1996.00,881.60"/>
    </edge>
    <edge id=":I12_0" function="internal">
        <lane id=":I12_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,952.80 2001.60,964.00"/>
    </edge>
    <edge id=":I12_1" function="internal">
        <lane id=":I12_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,958.40 1998.45,958.75 1999.85,959.59"/>
    </edge>
    <edge id=":I12_2" function="internal">
        <lane id=":I12_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,959.59 2000.20,959.80 2001.25,961.55 2001.60,964.00"/>
    </edge>
    <edge id=":I13_0" function="internal">
        <lane id=":I13_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1036.00 2001.60,1047.20"/>
    </edge>
    <edge id=":I13_1" function="internal">
        <lane id=":I13_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1036.00 2001.25,1038.45 2000.20,1040.20 1998.45,1041.25 1996.00,1041.60"/>
    </edge>
    <edge id=":I14_0" function="internal">
        <lane id=":I14_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1112.80 2001.60,1124.00"/>
    </edge>
    <edge id=":I14_1" function="internal">
        <lane id=":I14_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,1118.40 1998.45,1118.75 1999.85,1119.59"/>
    </edge>
    <edge id=":I14_2" function="internal">
        <lane id=":I14_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,1119.59 2000.20,1119.80 2001.25,1121.55 2001.60,1124.00"/>
    </edge>
    <edge id=":I15_0" function="internal">
        <lane id=":I15_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1196.00 2001.60,1207.20"/>
    </edge>
    <edge id=":I15_1" function="internal">
        <lane id=":I15_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1196.00 2001.25,1198.45 2000.20,1200.20 1998.45,1201.25 1996.00,1201.60"/>
    </edge>
    <edge id=":I16_0" function="internal">
        <lane id=":I16_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1272.80 2001.60,1284.00"/>
    </edge>
    <edge id=":I16_1" function="internal">
        <lane id=":I16_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,1278.40 1998.45,1278.75 1999.85,1279.59"/>
    </edge>
    <edge id=":I16_2" function="internal">
        <lane id=":I16_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,1279.59 2000.20,1279.80 2001.25,1281.55 2001.60,1284.00"/>
    </edge>
    <edge id=":I17_0" function="internal">
        <lane id=":I17_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1356.00 2001.60,1367.20"/>
    </edge>
    <edge id=":I17_1" function="internal">
        <lane id=":I17_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1356.00 2001.25,1358.45 2000.20,1360.20 1998.45,1361.25 1996.00,1361.60"/>
    </edge>
    <edge id=":I18_0" function="internal">
        <lane id=":I18_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1432.80 2001.60,1444.00"/>
    </edge>
    <edge id=":I18_1" function="internal">
        <lane id=":I18_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,1438.40 1998.45,1438.75 1999.85,1439.59"/>
    </edge>
    <edge id=":I18_2" function="internal">
        <lane id=":I18_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,1439.59 2000.20,1439.80 2001.25,1441.55 2001.60,1444.00"/>
    </edge>
    <edge id=":I19_0" function="internal">
        <lane id=":I19_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1516.00 2001.60,1527.20"/>
    </edge>
    <edge id=":I19_1" function="internal">
        <lane id=":I19_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1516.00 2001.25,1518.45 2000.20,1520.20 1998.45,1521.25 1996.00,1521.60"/>
    </edge>
    <edge id=":I2_0" function="internal">
        <lane id=":I2_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,152.80 2001.60,164.00"/>
    </edge>
    <edge id=":I2_1" function="internal">
        <lane id=":I2_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,158.40 1998.45,158.75 1999.85,159.59"/>
    </edge>
    <edge id=":I2_2" function="internal">
        <lane id=":I2_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,159.59 2000.20,159.80 2001.25,161.55 2001.60,164.00"/>
    </edge>
    <edge id=":I20_0" function="internal">
        <lane id=":I20_0_0" index="0" speed="11.18" length="9.40" shape="2001.60,1595.30 2001.60,1604.70"/>
    </edge>
    <edge id=":I20_1" function="internal">
        <lane id=":I20_1_0" index="0" speed="6.08" length="7.76" shape="2001.60,1595.30 2001.41,1598.06 2000.82,1600.03 1999.86,1601.21 1998.50,1601.60"/>
    </edge>
    <edge id=":I20_2" function="internal">
        <lane id=":I20_2_0" index="0" speed="6.08" length="0.95" shape="1998.50,1598.40 1999.41,1598.67"/>
    </edge>
    <edge id=":I20_3" function="internal">
        <lane id=":I20_3_0" index="0" speed="6.08" length="6.80" shape="1999.41,1598.67 1999.86,1598.79 2000.82,1599.98 2001.41,1601.94 2001.60,1604.70"/>
    </edge>
    <edge id=":I21_0" function="internal">
        <lane id=":I21_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1676.00 2001.60,1687.20"/>
    </edge>
    <edge id=":I21_1" function="internal">
        <lane id=":I21_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1676.00 2001.25,1678.45 2000.20,1680.20 1998.45,1681.25 1996.00,1681.60"/>
    </edge>
    <edge id=":I22_0" function="internal">
        <lane id=":I22_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1752.80 2001.60,1764.00"/>
    </edge>
    <edge id=":I22_1" function="internal">
        <lane id=":I22_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,1758.40 1998.45,1758.75 1999.85,1759.59"/>
    </edge>
    <edge id=":I22_2" function="internal">
        <lane id=":I22_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,1759.59 2000.20,1759.80 2001.25,1761.55 2001.60,1764.00"/>
    </edge>
    <edge id=":I23_0" function="internal">
        <lane id=":I23_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1836.00 2001.60,1847.20"/>
    </edge>
    <edge id=":I23_1" function="internal">
        <lane id=":I23_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1836.00 2001.25,1838.45 2000.20,1840.20 1998.45,1841.25 1996.00,1841.60"/>
    </edge>
    <edge id=":I24_0" function="internal">
        <lane id=":I24_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1912.80 2001.60,1924.00"/>
    </edge>
    <edge id=":I24_1" function="internal">
        <lane id=":I24_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,1918.40 1998.45,1918.75 1999.85,1919.59"/>
    </edge>
    <edge id=":I24_2" function="internal">
        <lane id=":I24_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,1919.59 2000.20,1919.80 2001.25,1921.55 2001.60,1924.00"/>
    </edge>
    <edge id=":I25_0" function="internal">
        <lane id=":I25_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,1996.00 2001.60,2007.20"/>
    </edge>
    <edge id=":I25_1" function="internal">
        <lane id=":I25_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,1996.00 2001.25,1998.45 2000.20,2000.20 1998.45,2001.25 1996.00,2001.60"/>
    </edge>
    <edge id=":I26_0" function="internal">
        <lane id=":I26_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,2072.80 2001.60,2084.00"/>
    </edge>
    <edge id=":I26_1" function="internal">
        <lane id=":I26_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,2078.40 1998.45,2078.75 1999.85,2079.59"/>
    </edge>
    <edge id=":I26_2" function="internal">
        <lane id=":I26_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,2079.59 2000.20,2079.80 2001.25,2081.55 2001.60,2084.00"/>
    </edge>
    <edge id=":I27_0" function="internal">
        <lane id=":I27_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,2156.00 2001.60,2167.20"/>
    </edge>
    <edge id=":I27_1" function="internal">
        <lane id=":I27_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,2156.00 2001.25,2158.45 2000.20,2160.20 1998.45,2161.25 1996.00,2161.60"/>
    </edge>
    <edge id=":I28_0" function="internal">
        <lane id=":I28_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,2232.80 2001.60,2244.00"/>
    </edge>
    <edge id=":I28_1" function="internal">
        <lane id=":I28_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,2238.40 1998.45,2238.75 1999.85,2239.59"/>
    </edge>
    <edge id=":I28_2" function="internal">
        <lane id=":I28_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,2239.59 2000.20,2239.80 2001.25,2241.55 2001.60,2244.00"/>
    </edge>
    <edge id=":I29_0" function="internal">
        <lane id=":I29_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,2316.00 2001.60,2327.20"/>
    </edge>
    <edge id=":I29_1" function="internal">
        <lane id=":I29_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,2316.00 2001.25,2318.45 2000.20,2320.20 1998.45,2321.25 1996.00,2321.60"/>
    </edge>
    <edge id=":I3_0" function="internal">
        <lane id=":I3_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,236.00 2001.60,247.20"/>
    </edge>
    <edge id=":I3_1" function="internal">
        <lane id=":I3_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,236.00 2001.25,238.45 2000.20,240.20 1998.45,241.25 1996.00,241.60"/>
    </edge>
    <edge id=":I30_0" function="internal">
        <lane id=":I30_0_0" index="0" speed="3.90" length="2.58" shape="2001.60,2400.00 2001.50,2400.70 2001.20,2401.20 2000.70,2401.50 2000.00,2401.60"/>
    </edge>
    <edge id=":I4_0" function="internal">
        <lane id=":I4_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,312.80 2001.60,324.00"/>
    </edge>
    <edge id=":I4_1" function="internal">
        <lane id=":I4_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,318.40 1998.45,318.75 1999.85,319.59"/>
    </edge>
    <edge id=":I4_2" function="internal">
        <lane id=":I4_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,319.59 2000.20,319.80 2001.25,321.55 2001.60,324.00"/>
    </edge>
    <edge id=":I5_0" function="internal">
        <lane id=":I5_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,396.00 2001.60,407.20"/>
    </edge>
    <edge id=":I5_1" function="internal">
        <lane id=":I5_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,396.00 2001.25,398.45 2000.20,400.20 1998.45,401.25 1996.00,401.60"/>
    </edge>
    <edge id=":I6_0" function="internal">
        <lane id=":I6_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,472.80 2001.60,484.00"/>
    </edge>
    <edge id=":I6_1" function="internal">
        <lane id=":I6_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,478.40 1998.45,478.75 1999.85,479.59"/>
    </edge>
    <edge id=":I6_2" function="internal">
        <lane id=":I6_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,479.59 2000.20,479.80 2001.25,481.55 2001.60,484.00"/>
    </edge>
    <edge id=":I7_0" function="internal">
        <lane id=":I7_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,556.00 2001.60,567.20"/>
    </edge>
    <edge id=":I7_1" function="internal">
        <lane id=":I7_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,556.00 2001.25,558.45 2000.20,560.20 1998.45,561.25 1996.00,561.60"/>
    </edge>
    <edge id=":I8_0" function="internal">
        <lane id=":I8_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,632.80 2001.60,644.00"/>
    </edge>
    <edge id=":I8_1" function="internal">
        <lane id=":I8_1_0" index="0" speed="6.51" length="4.11" shape="1996.00,638.40 1998.45,638.75 1999.85,639.59"/>
    </edge>
    <edge id=":I8_2" function="internal">
        <lane id=":I8_2_0" index="0" speed="6.51" length="4.93" shape="1999.85,639.59 2000.20,639.80 2001.25,641.55 2001.60,644.00"/>
    </edge>
    <edge id=":I9_0" function="internal">
        <lane id=":I9_0_0" index="0" speed="11.18" length="11.20" shape="2001.60,716.00 2001.60,727.20"/>
    </edge>
    <edge id=":I9_1" function="internal">
        <lane id=":I9_1_0" index="0" speed="6.51" length="9.03" shape="2001.60,716.00 2001.25,718.45 2000.20,720.20 1998.45,721.25 1996.00,721.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="11.18" length="72.80" shape="1.60,3.20 1.60,76.00"/>
    </edge>
    <edge id="A10A11" from="A10" to="A11" priority="-1">
        <lane id="A10A11_0" index="0" speed="11.18" length="68.80" shape="1.60,807.20 1.60,876.00"/>
    </edge>
    <edge id="A10B10" from="A10" to="B10" priority="-1">
        <lane id="A10B10_0" index="0" speed="11.18" length="235.60" shape="7.20,798.40 242.80,798.40"/>
    </edge>
    <edge id="A11A12" from="A11" to="A12" priority="-1">
        <lane id="A11A12_0" index="0" speed="11.18" length="65.60" shape="1.60,887.20 1.60,952.80"/>
    </edge>
    <edge id="A12A13" from="A12" to="A13" priority="-1">
        <lane id="A12A13_0" index="0" speed="11.18" length="72.00" shape="1.60,964.00 1.60,1036.00"/>
    </edge>
    <edge id="A12B12" from="A12" to="B12" priority="-1">
        <lane id="A12B12_0" index="0" speed="11.18" length="235.60" shape="7.20,958.40 242.80,958.40"/>
    </edge>
    <edge id="A13A14" from="A13" to="A14" priority="-1">
        <lane id="A13A14_0" index="0" speed="11.18" length="65.60" shape="1.60,1047.20 1.60,1112.80"/>
    </edge>
    <edge id="A14A15" from="A14" to="A15" priority="-1">
        <lane id="A14A15_0" index="0" speed="11.18" length="72.00" shape="1.60,1124.00 1.60,1196.00"/>
    </edge>
    <edge id="A14B14" from="A14" to="B14" priority="-1">
        <lane id="A14B14_0" index="0" speed="11.18" length="235.60" shape="7.20,1118.40 242.80,1118.40"/>
    </edge>
    <edge id="A15A16" from="A15" to="A16" priority="-1">
        <lane id="A15A16_0" index="0" speed="11.18" length="65.60" shape="1.60,1207.20 1.60,1272.80"/>
    </edge>
    <edge id="A16A17" from="A16" to="A17" priority="-1">
        <lane id="A16A17_0" index="0" speed="11.18" length="72.00" shape="1.60,1284.00 1.60,1356.00"/>
    </edge>
    <edge id="A16B16" from="A16" to="B16" priority="-1">
        <lane id="A16B16_0" index="0" speed="11.18" length="235.60" shape="7.20,1278.40 242.80,1278.40"/>
    </edge>
    <edge id="A17A18" from="A17" to="A18" priority="-1">
        <lane id="A17A18_0" index="0" speed="11.18" length="65.60" shape="1.60,1367.20 1.60,1432.80"/>
    </edge>
    <edge id="A18A19" from="A18" to="A19" priority="-1">
        <lane id="A18A19_0" index="0" speed="11.18" length="72.00" shape="1.60,1444.00 1.60,1516.00"/>
    </edge>
    <edge id="A18B18" from="A18" to="B18" priority="-1">
        <lane id="A18B18_0" index="0" speed="11.18" length="235.60" shape="7.20,1438.40 242.80,1438.40"/>
    </edge>
    <edge id="A19A20" from="A19" to="A20" priority="-1">
        <lane id="A19A20_0" index="0" speed="11.18" length="65.60" shape="1.60,1527.20 1.60,1592.80"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="11.18" length="65.60" shape="1.60,87.20 1.60,152.80"/>
    </edge>
    <edge id="A20A21" from="A20" to="A21" priority="-1">
        <lane id="A20A21_0" index="0" speed="11.18" length="68.80" shape="1.60,1607.20 1.60,1676.00"/>
    </edge>
    <edge id="A20B20" from="A20" to="B20" priority="-1">
        <lane id="A20B20_0" index="0" speed="11.18" length="235.60" shape="7.20,1598.40 242.80,1598.40"/>
    </edge>
    <edge id="A21A22" from="A21" to="A22" priority="-1">
        <lane id="A21A22_0" index="0" speed="11.18" length="65.60" shape="1.60,1687.20 1.60,1752.80"/>
    </edge>
    <edge id="A22A23" from="A22" to="A23" priority="-1">
        <lane id="A22A23_0" index="0" speed="11.18" length="72.00" shape="1.60,1764.00 1.60,1836.00"/>
    </edge>
    <edge id="A22B22" from="A22" to="B22" priority="-1">
        <lane id="A22B22_0" index="0" speed="11.18" length="235.60" shape="7.20,1758.40 242.80,1758.40"/>
    </edge>
    <edge id="A23A24" from="A23" to="A24" priority="-1">
        <lane id="A23A24_0" index="0" speed="11.18" length="65.60" shape="1.60,1847.20 1.60,1912.80"/>
    </edge>
    <edge id="A24A25" from="A24" to="A25" priority="-1">
        <lane id="A24A25_0" index="0" speed="11.18" length="72.00" shape="1.60,1924.00 1.60,1996.00"/>
    </edge>
    <edge id="A24B24" from="A24" to="B24" priority="-1">
        <lane id="A24B24_0" index="0" speed="11.18" length="235.60" shape="7.20,1918.40 242.80,1918.40"/>
    </edge>
    <edge id="A25A26" from="A25" to="A26" priority="-1">
        <lane id="A25A26_0" index="0" speed="11.18" length="65.60" shape="1.60,2007.20 1.60,2072.80"/>
    </edge>
    <edge id="A26A27" from="A26" to="A27" priority="-1">
        <lane id="A26A27_0" index="0" speed="11.18" length="72.00" shape="1.60,2084.00 1.60,2156.00"/>
    </edge>
    <edge id="A26B26" from="A26" to="B26" priority="-1">
        <lane id="A26B26_0" index="0" speed="11.18" length="235.60" shape="7.20,2078.40 242.80,2078.40"/>
    </edge>
    <edge id="A27A28" from="A27" to="A28" priority="-1">
        <lane id="A27A28_0" index="0" speed="11.18" length="65.60" shape="1.60,2167.20 1.60,2232.80"/>
    </edge>
    <edge id="A28A29" from="A28" to="A29" priority="-1">
        <lane id="A28A29_0" index="0" speed="11.18" length="72.00" shape="1.60,2244.00 1.60,2316.00"/>
    </edge>
    <edge id="A28B28" from="A28" to="B28" priority="-1">
        <lane id="A28B28_0" index="0" speed="11.18" length="235.60" shape="7.20,2238.40 242.80,2238.40"/>
    </edge>
    <edge id="A29A30" from="A29" to="A30" priority="-1">
        <lane id="A29A30_0" index="0" speed="11.18" length="69.60" shape="1.60,2327.20 1.60,2396.80"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="11.18" length="72.00" shape="1.60,164.00 1.60,236.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="11.18" length="235.60" shape="7.20,158.40 242.80,158.40"/>
    </edge>
    <edge id="A30B30" from="A30" to="B30" priority="-1">
        <lane id="A30B30_0" index="0" speed="11.18" length="239.60" shape="3.20,2398.40 242.80,2398.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="11.18" length="65.60" shape="1.60,247.20 1.60,312.80"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="11.18" length="72.00" shape="1.60,324.00 1.60,396.00"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="11.18" length="235.60" shape="7.20,318.40 242.80,318.40"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="11.18" length="65.60" shape="1.60,407.20 1.60,472.80"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="11.18" length="72.00" shape="1.60,484.00 1.60,556.00"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="11.18" length="235.60" shape="7.20,478.40 242.80,478.40"/>
    </edge>
    <edge id="A7A8" from="A7" to="A8" priority="-1">
        <lane id="A7A8_0" index="0" speed="11.18" length="65.60" shape="1.60,567.20 1.60,632.80"/>
    </edge>
    <edge id="A8A9" from="A8" to="A9" priority="-1">
        <lane id="A8A9_0" index="0" speed="11.18" length="72.00" shape="1.60,644.00 1.60,716.00"/>
    </edge>
    <edge id="A8B8" from="A8" to="B8" priority="-1">
        <lane id="A8B8_0" index="0" speed="11.18" length="235.60" shape="7.20,638.40 242.80,638.40"/>
    </edge>
    <edge id="A9A10" from="A9" to="A10" priority="-1">
        <lane id="A9A10_0" index="0" speed="11.18" length="65.60" shape="1.60,727.20 1.60,792.80"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="11.18" length="239.60" shape="242.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="11.18" length="242.00" shape="254.00,-1.60 496.00,-1.60"/>
    </edge>
    <edge id="B10A10" from="B10" to="A10" priority="-1">
        <lane id="B10A10_0" index="0" speed="11.18" length="235.60" shape="242.80,801.60 7.20,801.60"/>
    </edge>
    <edge id="B10B9" from="B10" to="B9" priority="-1">
        <lane id="B10B9_0" index="0" speed="11.18" length="65.60" shape="248.40,792.80 248.40,727.20"/>
    </edge>
    <edge id="B10C10" from="B10" to="C10" priority="-1">
        <lane id="B10C10_0" index="0" speed="11.18" length="242.00" shape="254.00,798.40 496.00,798.40"/>
    </edge>
    <edge id="B11A11" from="B11" to="A11" priority="-1">
        <lane id="B11A11_0" index="0" speed="11.18" length="235.60" shape="242.80,881.60 7.20,881.60"/>
    </edge>
    <edge id="B11B10" from="B11" to="B10" priority="-1">
        <lane id="B11B10_0" index="0" speed="11.18" length="68.80" shape="248.40,876.00 248.40,807.20"/>
    </edge>
    <edge id="B12B11" from="B12" to="B11" priority="-1">
        <lane id="B12B11_0" index="0" speed="11.18" length="65.60" shape="248.40,952.80 248.40,887.20"/>
    </edge>
    <edge id="B12C12" from="B12" to="C12" priority="-1">
        <lane id="B12C12_0" index="0" speed="11.18" length="242.00" shape="254.00,958.40 496.00,958.40"/>
    </edge>
    <edge id="B13A13" from="B13" to="A13" priority="-1">
        <lane id="B13A13_0" index="0" speed="11.18" length="235.60" shape="242.80,1041.60 7.20,1041.60"/>
    </edge>
    <edge id="B13B12" from="B13" to="B12" priority="-1">
        <lane id="B13B12_0" index="0" speed="11.18" length="72.00" shape="248.40,1036.00 248.40,964.00"/>
    </edge>
    <edge id="B14B13" from="B14" to="B13" priority="-1">
        <lane id="B14B13_0" index="0" speed="11.18" length="65.60" shape="248.40,1112.80 248.40,1047.20"/>
    </edge>
    <edge id="B14C14" from="B14" to="C14" priority="-1">
        <lane id="B14C14_0" index="0" speed="11.18" length="242.00" shape="254.00,1118.40 496.00,1118.40"/>
    </edge>
    <edge id="B15A15" from="B15" to="A15" priority="-1">
        <lane id="B15A15_0" index="0" speed="11.18" length="235.60" shape="242.80,1201.60 7.20,1201.60"/>
    </edge>
    <edge id="B15B14" from="B15" to="B14" priority="-1">
        <lane id="B15B14_0" index="0" speed="11.18" length="72.00" shape="248.40,1196.00 248.40,1124.00"/>
    </edge>
    <edge id="B16B15" from="B16" to="B15" priority="-1">
        <lane id="B16B15_0" index="0" speed="11.18" length="65.60" shape="248.40,1272.80 248.40,1207.20"/>
    </edge>
    <edge id="B16C16" from="B16" to="C16" priority="-1">
        <lane id="B16C16_0" index="0" speed="11.18" length="242.00" shape="254.00,1278.40 496.00,1278.40"/>
    </edge>
    <edge id="B17A17" from="B17" to="A17" priority="-1">
        <lane id="B17A17_0" index="0" speed="11.18" length="235.60" shape="242.80,1361.60 7.20,1361.60"/>
    </edge>
    <edge id="B17B16" from="B17" to="B16" priority="-1">
        <lane id="B17B16_0" index="0" speed="11.18" length="72.00" shape="248.40,1356.00 248.40,1284.00"/>
    </edge>
    <edge id="B18B17" from="B18" to="B17" priority="-1">
        <lane id="B18B17_0" index="0" speed="11.18" length="65.60" shape="248.40,1432.80 248.40,1367.20"/>
    </edge>
    <edge id="B18C18" from="B18" to="C18" priority="-1">
        <lane id="B18C18_0" index="0" speed="11.18" length="242.00" shape="254.00,1438.40 496.00,1438.40"/>
    </edge>
    <edge id="B19A19" from="B19" to="A19" priority="-1">
        <lane id="B19A19_0" index="0" speed="11.18" length="235.60" shape="242.80,1521.60 7.20,1521.60"/>
    </edge>
    <edge id="B19B18" from="B19" to="B18" priority="-1">
        <lane id="B19B18_0" index="0" speed="11.18" length="72.00" shape="248.40,1516.00 248.40,1444.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.18" length="235.60" shape="242.80,81.60 7.20,81.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="11.18" length="68.80" shape="248.40,76.00 248.40,7.20"/>
    </edge>
    <edge id="B20A20" from="B20" to="A20" priority="-1">
        <lane id="B20A20_0" index="0" speed="11.18" length="235.60" shape="242.80,1601.60 7.20,1601.60"/>
    </edge>
    <edge id="B20B19" from="B20" to="B19" priority="-1">
        <lane id="B20B19_0" index="0" speed="11.18" length="65.60" shape="248.40,1592.80 248.40,1527.20"/>
    </edge>
    <edge id="B20C20" from="B20" to="C20" priority="-1">
        <lane id="B20C20_0" index="0" speed="11.18" length="242.00" shape="254.00,1598.40 496.00,1598.40"/>
    </edge>
    <edge id="B21A21" from="B21" to="A21" priority="-1">
        <lane id="B21A21_0" index="0" speed="11.18" length="235.60" shape="242.80,1681.60 7.20,1681.60"/>
    </edge>
    <edge id="B21B20" from="B21" to="B20" priority="-1">
        <lane id="B21B20_0" index="0" speed="11.18" length="68.80" shape="248.40,1676.00 248.40,1607.20"/>
    </edge>
    <edge id="B22B21" from="B22" to="B21" priority="-1">
        <lane id="B22B21_0" index="0" speed="11.18" length="65.60" shape="248.40,1752.80 248.40,1687.20"/>
    </edge>
    <edge id="B22C22" from="B22" to="C22" priority="-1">
        <lane id="B22C22_0" index="0" speed="11.18" length="242.00" shape="254.00,1758.40 496.00,1758.40"/>
    </edge>
    <edge id="B23A23" from="B23" to="A23" priority="-1">
        <lane id="B23A23_0" index="0" speed="11.18" length="235.60" shape="242.80,1841.60 7.20,1841.60"/>
    </edge>
    <edge id="B23B22" from="B23" to="B22" priority="-1">
        <lane id="B23B22_0" index="0" speed="11.18" length="72.00" shape="248.40,1836.00 248.40,1764.00"/>
    </edge>
    <edge id="B24B23" from="B24" to="B23" priority="-1">
        <lane id="B24B23_0" index="0" speed="11.18" length="65.60" shape="248.40,1912.80 248.40,1847.20"/>
    </edge>
    <edge id="B24C24" from="B24" to="C24" priority="-1">
        <lane id="B24C24_0" index="0" speed="11.18" length="242.00" shape="254.00,1918.40 496.00,1918.40"/>
    </edge>
    <edge id="B25A25" from="B25" to="A25" priority="-1">
        <lane id="B25A25_0" index="0" speed="11.18" length="235.60" shape="242.80,2001.60 7.20,2001.60"/>
    </edge>
    <edge id="B25B24" from="B25" to="B24" priority="-1">
        <lane id="B25B24_0" index="0" speed="11.18" length="72.00" shape="248.40,1996.00 248.40,1924.00"/>
    </edge>
    <edge id="B26B25" from="B26" to="B25" priority="-1">
        <lane id="B26B25_0" index="0" speed="11.18" length="65.60" shape="248.40,2072.80 248.40,2007.20"/>
    </edge>
    <edge id="B26C26" from="B26" to="C26" priority="-1">
        <lane id="B26C26_0" index="0" speed="11.18" length="242.00" shape="254.00,2078.40 496.00,2078.40"/>
    </edge>
    <edge id="B27A27" from="B27" to="A27" priority="-1">
        <lane id="B27A27_0" index="0" speed="11.18" length="235.60" shape="242.80,2161.60 7.20,2161.60"/>
    </edge>
    <edge id="B27B26" from="B27" to="B26" priority="-1">
        <lane id="B27B26_0" index="0" speed="11.18" length="72.00" shape="248.40,2156.00 248.40,2084.00"/>
    </edge>
    <edge id="B28B27" from="B28" to="B27" priority="-1">
        <lane id="B28B27_0" index="0" speed="11.18" length="65.60" shape="248.40,2232.80 248.40,2167.20"/>
    </edge>
    <edge id="B28C28" from="B28" to="C28" priority="-1">
        <lane id="B28C28_0" index="0" speed="11.18" length="242.00" shape="254.00,2238.40 496.00,2238.40"/>
    </edge>
    <edge id="B29A29" from="B29" to="A29" priority="-1">
        <lane id="B29A29_0" index="0" speed="11.18" length="235.60" shape="242.80,2321.60 7.20,2321.60"/>
    </edge>
    <edge id="B29B28" from="B29" to="B28" priority="-1">
        <lane id="B29B28_0" index="0" speed="11.18" length="72.00" shape="248.40,2316.00 248.40,2244.00"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.18" length="65.60" shape="248.40,152.80 248.40,87.20"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="11.18" length="242.00" shape="254.00,158.40 496.00,158.40"/>
    </edge>
    <edge id="B30B29" from="B30" to="B29" priority="-1">
        <lane id="B30B29_0" index="0" speed="11.18" length="65.60" shape="248.40,2392.80 248.40,2327.20"/>
    </edge>
    <edge id="B30C30" from="B30" to="C30" priority="-1">
        <lane id="B30C30_0" index="0" speed="11.18" length="242.00" shape="254.00,2398.40 496.00,2398.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="11.18" length="235.60" shape="242.80,241.60 7.20,241.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.18" length="72.00" shape="248.40,236.00 248.40,164.00"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="11.18" length="65.60" shape="248.40,312.80 248.40,247.20"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="11.18" length="242.00" shape="254.00,318.40 496.00,318.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="11.18" length="235.60" shape="242.80,401.60 7.20,401.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="11.18" length="72.00" shape="248.40,396.00 248.40,324.00"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="11.18" length="65.60" shape="248.40,472.80 248.40,407.20"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="11.18" length="242.00" shape="254.00,478.40 496.00,478.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="11.18" length="235.60" shape="242.80,561.60 7.20,561.60"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="11.18" length="72.00" shape="248.40,556.00 248.40,484.00"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="11.18" length="65.60" shape="248.40,632.80 248.40,567.20"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="-1">
        <lane id="B8C8_0" index="0" speed="11.18" length="242.00" shape="254.00,638.40 496.00,638.40"/>
    </edge>
    <edge id="B9A9" from="B9" to="A9" priority="-1">
        <lane id="B9A9_0" index="0" speed="11.18" length="235.60" shape="242.80,721.60 7.20,721.60"/>
    </edge>
    <edge id="B9B8" from="B9" to="B8" priority="-1">
        <lane id="B9B8_0" index="0" speed="11.18" length="72.00" shape="248.40,716.00 248.40,644.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="11.18" length="242.00" shape="496.00,1.60 254.00,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="11.18" length="68.80" shape="501.60,7.20 501.60,76.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="11.18" length="235.60" shape="507.20,-1.60 742.80,-1.60"/>
    </edge>
    <edge id="C10B10" from="C10" to="B10" priority="-1">
        <lane id="C10B10_0" index="0" speed="11.18" length="242.00" shape="496.00,801.60 254.00,801.60"/>
    </edge>
    <edge id="C10C11" from="C10" to="C11" priority="-1">
        <lane id="C10C11_0" index="0" speed="11.18" length="68.80" shape="501.60,807.20 501.60,876.00"/>
    </edge>
    <edge id="C10D10" from="C10" to="D10" priority="-1">
        <lane id="C10D10_0" index="0" speed="11.18" length="235.60" shape="507.20,798.40 742.80,798.40"/>
    </edge>
    <edge id="C11B11" from="C11" to="B11" priority="-1">
        <lane id="C11B11_0" index="0" speed="11.18" length="242.00" shape="496.00,881.60 254.00,881.60"/>
    </edge>
    <edge id="C11C12" from="C11" to="C12" priority="-1">
        <lane id="C11C12_0" index="0" speed="11.18" length="65.60" shape="501.60,887.20 501.60,952.80"/>
    </edge>
    <edge id="C12C13" from="C12" to="C13" priority="-1">
        <lane id="C12C13_0" index="0" speed="11.18" length="72.00" shape="501.60,964.00 501.60,1036.00"/>
    </edge>
    <edge id="C12D12" from="C12" to="D12" priority="-1">
        <lane id="C12D12_0" index="0" speed="11.18" length="235.60" shape="507.20,958.40 742.80,958.40"/>
    </edge>
    <edge id="C13B13" from="C13" to="B13" priority="-1">
        <lane id="C13B13_0" index="0" speed="11.18" length="242.00" shape="496.00,1041.60 254.00,1041.60"/>
    </edge>
    <edge id="C13C14" from="C13" to="C14" priority="-1">
        <lane id="C13C14_0" index="0" speed="11.18" length="65.60" shape="501.60,1047.20 501.60,1112.80"/>
    </edge>
    <edge id="C14C15" from="C14" to="C15" priority="-1">
        <lane id="C14C15_0" index="0" speed="11.18" length="72.00" shape="501.60,1124.00 501.60,1196.00"/>
    </edge>
    <edge id="C14D14" from="C14" to="D14" priority="-1">
        <lane id="C14D14_0" index="0" speed="11.18" length="235.60" shape="507.20,1118.40 742.80,1118.40"/>
    </edge>
    <edge id="C15B15" from="C15" to="B15" priority="-1">
        <lane id="C15B15_0" index="0" speed="11.18" length="242.00" shape="496.00,1201.60 254.00,1201.60"/>
    </edge>
    <edge id="C15C16" from="C15" to="C16" priority="-1">
        <lane id="C15C16_0" index="0" speed="11.18" length="65.60" shape="501.60,1207.20 501.60,1272.80"/>
    </edge>
    <edge id="C16C17" from="C16" to="C17" priority="-1">
        <lane id="C16C17_0" index="0" speed="11.18" length="72.00" shape="501.60,1284.00 501.60,1356.00"/>
    </edge>
    <edge id="C16D16" from="C16" to="D16" priority="-1">
        <lane id="C16D16_0" index="0" speed="11.18" length="235.60" shape="507.20,1278.40 742.80,1278.40"/>
    </edge>
    <edge id="C17B17" from="C17" to="B17" priority="-1">
        <lane id="C17B17_0" index="0" speed="11.18" length="242.00" shape="496.00,1361.60 254.00,1361.60"/>
    </edge>
    <edge id="C17C18" from="C17" to="C18" priority="-1">
        <lane id="C17C18_0" index="0" speed="11.18" length="65.60" shape="501.60,1367.20 501.60,1432.80"/>
    </edge>
    <edge id="C18C19" from="C18" to="C19" priority="-1">
        <lane id="C18C19_0" index="0" speed="11.18" length="72.00" shape="501.60,1444.00 501.60,1516.00"/>
    </edge>
    <edge id="C18D18" from="C18" to="D18" priority="-1">
        <lane id="C18D18_0" index="0" speed="11.18" length="235.60" shape="507.20,1438.40 742.80,1438.40"/>
    </edge>
    <edge id="C19B19" from="C19" to="B19" priority="-1">
        <lane id="C19B19_0" index="0" speed="11.18" length="242.00" shape="496.00,1521.60 254.00,1521.60"/>
    </edge>
    <edge id="C19C20" from="C19" to="C20" priority="-1">
        <lane id="C19C20_0" index="0" speed="11.18" length="65.60" shape="501.60,1527.20 501.60,1592.80"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="11.18" length="242.00" shape="496.00,81.60 254.00,81.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="11.18" length="65.60" shape="501.60,87.20 501.60,152.80"/>
    </edge>
    <edge id="C20B20" from="C20" to="B20" priority="-1">
        <lane id="C20B20_0" index="0" speed="11.18" length="242.00" shape="496.00,1601.60 254.00,1601.60"/>
    </edge>
    <edge id="C20C21" from="C20" to="C21" priority="-1">
        <lane id="C20C21_0" index="0" speed="11.18" length="68.80" shape="501.60,1607.20 501.60,1676.00"/>
    </edge>
    <edge id="C20D20" from="C20" to="D20" priority="-1">
        <lane id="C20D20_0" index="0" speed="11.18" length="235.60" shape="507.20,1598.40 742.80,1598.40"/>
    </edge>
    <edge id="C21B21" from="C21" to="B21" priority="-1">
        <lane id="C21B21_0" index="0" speed="11.18" length="242.00" shape="496.00,1681.60 254.00,1681.60"/>
    </edge>
    <edge id="C21C22" from="C21" to="C22" priority="-1">
        <lane id="C21C22_0" index="0" speed="11.18" length="65.60" shape="501.60,1687.20 501.60,1752.80"/>
    </edge>
    <edge id="C22C23" from="C22" to="C23" priority="-1">
        <lane id="C22C23_0" index="0" speed="11.18" length="72.00" shape="501.60,1764.00 501.60,1836.00"/>
    </edge>
    <edge id="C22D22" from="C22" to="D22" priority="-1">
        <lane id="C22D22_0" index="0" speed="11.18" length="235.60" shape="507.20,1758.40 742.80,1758.40"/>
    </edge>
    <edge id="C23B23" from="C23" to="B23" priority="-1">
        <lane id="C23B23_0" index="0" speed="11.18" length="242.00" shape="496.00,1841.60 254.00,1841.60"/>
    </edge>
    <edge id="C23C24" from="C23" to="C24" priority="-1">
        <lane id="C23C24_0" index="0" speed="11.18" length="65.60" shape="501.60,1847.20 501.60,1912.80"/>
    </edge>
    <edge id="C24C25" from="C24" to="C25" priority="-1">
        <lane id="C24C25_0" index="0" speed="11.18" length="72.00" shape="501.60,1924.00 501.60,1996.00"/>
    </edge>
    <edge id="C24D24" from="C24" to="D24" priority="-1">
        <lane id="C24D24_0" index="0" speed="11.18" length="235.60" shape="507.20,1918.40 742.80,1918.40"/>
    </edge>
    <edge id="C25B25" from="C25" to="B25" priority="-1">
        <lane id="C25B25_0" index="0" speed="11.18" length="242.00" shape="496.00,2001.60 254.00,2001.60"/>
    </edge>
    <edge id="C25C26" from="C25" to="C26" priority="-1">
        <lane id="C25C26_0" index="0" speed="11.18" length="65.60" shape="501.60,2007.20 501.60,2072.80"/>
    </edge>
    <edge id="C26C27" from="C26" to="C27" priority="-1">
        <lane id="C26C27_0" index="0" speed="11.18" length="72.00" shape="501.60,2084.00 501.60,2156.00"/>
    </edge>
    <edge id="C26D26" from="C26" to="D26" priority="-1">
        <lane id="C26D26_0" index="0" speed="11.18" length="235.60" shape="507.20,2078.40 742.80,2078.40"/>
    </edge>
    <edge id="C27B27" from="C27" to="B27" priority="-1">
        <lane id="C27B27_0" index="0" speed="11.18" length="242.00" shape="496.00,2161.60 254.00,2161.60"/>
    </edge>
    <edge id="C27C28" from="C27" to="C28" priority="-1">
        <lane id="C27C28_0" index="0" speed="11.18" length="65.60" shape="501.60,2167.20 501.60,2232.80"/>
    </edge>
    <edge id="C28C29" from="C28" to="C29" priority="-1">
        <lane id="C28C29_0" index="0" speed="11.18" length="72.00" shape="501.60,2244.00 501.60,2316.00"/>
    </edge>
    <edge id="C28D28" from="C28" to="D28" priority="-1">
        <lane id="C28D28_0" index="0" speed="11.18" length="235.60" shape="507.20,2238.40 742.80,2238.40"/>
    </edge>
    <edge id="C29B29" from="C29" to="B29" priority="-1">
        <lane id="C29B29_0" index="0" speed="11.18" length="242.00" shape="496.00,2321.60 254.00,2321.60"/>
    </edge>
    <edge id="C29C30" from="C29" to="C30" priority="-1">
        <lane id="C29C30_0" index="0" speed="11.18" length="65.60" shape="501.60,2327.20 501.60,2392.80"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="11.18" length="72.00" shape="501.60,164.00 501.60,236.00"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="11.18" length="235.60" shape="507.20,158.40 742.80,158.40"/>
    </edge>
    <edge id="C30B30" from="C30" to="B30" priority="-1">
        <lane id="C30B30_0" index="0" speed="11.18" length="242.00" shape="496.00,2401.60 254.00,2401.60"/>
    </edge>
    <edge id="C30D30" from="C30" to="D30" priority="-1">
        <lane id="C30D30_0" index="0" speed="11.18" length="235.60" shape="507.20,2398.40 742.80,2398.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="11.18" length="242.00" shape="496.00,241.60 254.00,241.60"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="11.18" length="65.60" shape="501.60,247.20 501.60,312.80"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="11.18" length="72.00" shape="501.60,324.00 501.60,396.00"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="11.18" length="235.60" shape="507.20,318.40 742.80,318.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="11.18" length="242.00" shape="496.00,401.60 254.00,401.60"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="11.18" length="65.60" shape="501.60,407.20 501.60,472.80"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="11.18" length="72.00" shape="501.60,484.00 501.60,556.00"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="11.18" length="235.60" shape="507.20,478.40 742.80,478.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="11.18" length="242.00" shape="496.00,561.60 254.00,561.60"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="-1">
        <lane id="C7C8_0" index="0" speed="11.18" length="65.60" shape="501.60,567.20 501.60,632.80"/>
    </edge>
    <edge id="C8C9" from="C8" to="C9" priority="-1">
        <lane id="C8C9_0" index="0" speed="11.18" length="72.00" shape="501.60,644.00 501.60,716.00"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="-1">
        <lane id="C8D8_0" index="0" speed="11.18" length="235.60" shape="507.20,638.40 742.80,638.40"/>
    </edge>
    <edge id="C9B9" from="C9" to="B9" priority="-1">
        <lane id="C9B9_0" index="0" speed="11.18" length="242.00" shape="496.00,721.60 254.00,721.60"/>
    </edge>
    <edge id="C9C10" from="C9" to="C10" priority="-1">
        <lane id="C9C10_0" index="0" speed="11.18" length="65.60" shape="501.60,727.20 501.60,792.80"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="11.18" length="235.60" shape="742.80,1.60 507.20,1.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="11.18" length="242.00" shape="754.00,-1.60 996.00,-1.60"/>
    </edge>
    <edge id="D10C10" from="D10" to="C10" priority="-1">
        <lane id="D10C10_0" index="0" speed="11.18" length="235.60" shape="742.80,801.60 507.20,801.60"/>
    </edge>
    <edge id="D10D9" from="D10" to="D9" priority="-1">
        <lane id="D10D9_0" index="0" speed="11.18" length="65.60" shape="748.40,792.80 748.40,727.20"/>
    </edge>
    <edge id="D10E10" from="D10" to="E10" priority="-1">
        <lane id="D10E10_0" index="0" speed="11.18" length="242.00" shape="754.00,798.40 996.00,798.40"/>
    </edge>
    <edge id="D11C11" from="D11" to="C11" priority="-1">
        <lane id="D11C11_0" index="0" speed="11.18" length="235.60" shape="742.80,881.60 507.20,881.60"/>
    </edge>
    <edge id="D11D10" from="D11" to="D10" priority="-1">
        <lane id="D11D10_0" index="0" speed="11.18" length="68.80" shape="748.40,876.00 748.40,807.20"/>
    </edge>
    <edge id="D12D11" from="D12" to="D11" priority="-1">
        <lane id="D12D11_0" index="0" speed="11.18" length="65.60" shape="748.40,952.80 748.40,887.20"/>
    </edge>
    <edge id="D12E12" from="D12" to="E12" priority="-1">
        <lane id="D12E12_0" index="0" speed="11.18" length="242.00" shape="754.00,958.40 996.00,958.40"/>
    </edge>
    <edge id="D13C13" from="D13" to="C13" priority="-1">
        <lane id="D13C13_0" index="0" speed="11.18" length="235.60" shape="742.80,1041.60 507.20,1041.60"/>
    </edge>
    <edge id="D13D12" from="D13" to="D12" priority="-1">
        <lane id="D13D12_0" index="0" speed="11.18" length="72.00" shape="748.40,1036.00 748.40,964.00"/>
    </edge>
    <edge id="D14D13" from="D14" to="D13" priority="-1">
        <lane id="D14D13_0" index="0" speed="11.18" length="65.60" shape="748.40,1112.80 748.40,1047.20"/>
    </edge>
    <edge id="D14E14" from="D14" to="E14" priority="-1">
        <lane id="D14E14_0" index="0" speed="11.18" length="242.00" shape="754.00,1118.40 996.00,1118.40"/>
    </edge>
    <edge id="D15C15" from="D15" to="C15" priority="-1">
        <lane id="D15C15_0" index="0" speed="11.18" length="235.60" shape="742.80,1201.60 507.20,1201.60"/>
    </edge>
    <edge id="D15D14" from="D15" to="D14" priority="-1">
        <lane id="D15D14_0" index="0" speed="11.18" length="72.00" shape="748.40,1196.00 748.40,1124.00"/>
    </edge>
    <edge id="D16D15" from="D16" to="D15" priority="-1">
        <lane id="D16D15_0" index="0" speed="11.18" length="65.60" shape="748.40,1272.80 748.40,1207.20"/>
    </edge>
    <edge id="D16E16" from="D16" to="E16" priority="-1">
        <lane id="D16E16_0" index="0" speed="11.18" length="242.00" shape="754.00,1278.40 996.00,1278.40"/>
    </edge>
    <edge id="D17C17" from="D17" to="C17" priority="-1">
        <lane id="D17C17_0" index="0" speed="11.18" length="235.60" shape="742.80,1361.60 507.20,1361.60"/>
    </edge>
    <edge id="D17D16" from="D17" to="D16" priority="-1">
        <lane id="D17D16_0" index="0" speed="11.18" length="72.00" shape="748.40,1356.00 748.40,1284.00"/>
    </edge>
    <edge id="D18D17" from="D18" to="D17" priority="-1">
        <lane id="D18D17_0" index="0" speed="11.18" length="65.60" shape="748.40,1432.80 748.40,1367.20"/>
    </edge>
    <edge id="D18E18" from="D18" to="E18" priority="-1">
        <lane id="D18E18_0" index="0" speed="11.18" length="242.00" shape="754.00,1438.40 996.00,1438.40"/>
    </edge>
    <edge id="D19C19" from="D19" to="C19" priority="-1">
        <lane id="D19C19_0" index="0" speed="11.18" length="235.60" shape="742.80,1521.60 507.20,1521.60"/>
    </edge>
    <edge id="D19D18" from="D19" to="D18" priority="-1">
        <lane id="D19D18_0" index="0" speed="11.18" length="72.00" shape="748.40,1516.00 748.40,1444.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="11.18" length="235.60" shape="742.80,81.60 507.20,81.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="11.18" length="68.80" shape="748.40,76.00 748.40,7.20"/>
    </edge>
    <edge id="D20C20" from="D20" to="C20" priority="-1">
        <lane id="D20C20_0" index="0" speed="11.18" length="235.60" shape="742.80,1601.60 507.20,1601.60"/>
    </edge>
    <edge id="D20D19" from="D20" to="D19" priority="-1">
        <lane id="D20D19_0" index="0" speed="11.18" length="65.60" shape="748.40,1592.80 748.40,1527.20"/>
    </edge>
    <edge id="D20E20" from="D20" to="E20" priority="-1">
        <lane id="D20E20_0" index="0" speed="11.18" length="242.00" shape="754.00,1598.40 996.00,1598.40"/>
    </edge>
    <edge id="D21C21" from="D21" to="C21" priority="-1">
        <lane id="D21C21_0" index="0" speed="11.18" length="235.60" shape="742.80,1681.60 507.20,1681.60"/>
    </edge>
    <edge id="D21D20" from="D21" to="D20" priority="-1">
        <lane id="D21D20_0" index="0" speed="11.18" length="68.80" shape="748.40,1676.00 748.40,1607.20"/>
    </edge>
    <edge id="D22D21" from="D22" to="D21" priority="-1">
        <lane id="D22D21_0" index="0" speed="11.18" length="65.60" shape="748.40,1752.80 748.40,1687.20"/>
    </edge>
    <edge id="D22E22" from="D22" to="E22" priority="-1">
        <lane id="D22E22_0" index="0" speed="11.18" length="242.00" shape="754.00,1758.40 996.00,1758.40"/>
    </edge>
    <edge id="D23C23" from="D23" to="C23" priority="-1">
        <lane id="D23C23_0" index="0" speed="11.18" length="235.60" shape="742.80,1841.60 507.20,1841.60"/>
    </edge>
    <edge id="D23D22" from="D23" to="D22" priority="-1">
        <lane id="D23D22_0" index="0" speed="11.18" length="72.00" shape="748.40,1836.00 748.40,1764.00"/>
    </edge>
    <edge id="D24D23" from="D24" to="D23" priority="-1">
        <lane id="D24D23_0" index="0" speed="11.18" length="65.60" shape="748.40,1912.80 748.40,1847.20"/>
    </edge>
    <edge id="D24E24" from="D24" to="E24" priority="-1">
        <lane id="D24E24_0" index="0" speed="11.18" length="242.00" shape="754.00,1918.40 996.00,1918.40"/>
    </edge>
    <edge id="D25C25" from="D25" to="C25" priority="-1">
        <lane id="D25C25_0" index="0" speed="11.18" length="235.60" shape="742.80,2001.60 507.20,2001.60"/>
    </edge>
    <edge id="D25D24" from="D25" to="D24" priority="-1">
        <lane id="D25D24_0" index="0" speed="11.18" length="72.00" shape="748.40,1996.00 748.40,1924.00"/>
    </edge>
    <edge id="D26D25" from="D26" to="D25" priority="-1">
        <lane id="D26D25_0" index="0" speed="11.18" length="65.60" shape="748.40,2072.80 748.40,2007.20"/>
    </edge>
    <edge id="D26E26" from="D26" to="E26" priority="-1">
        <lane id="D26E26_0" index="0" speed="11.18" length="242.00" shape="754.00,2078.40 996.00,2078.40"/>
    </edge>
    <edge id="D27C27" from="D27" to="C27" priority="-1">
        <lane id="D27C27_0" index="0" speed="11.18" length="235.60" shape="742.80,2161.60 507.20,2161.60"/>
    </edge>
    <edge id="D27D26" from="D27" to="D26" priority="-1">
        <lane id="D27D26_0" index="0" speed="11.18" length="72.00" shape="748.40,2156.00 748.40,2084.00"/>
    </edge>
    <edge id="D28D27" from="D28" to="D27" priority="-1">
        <lane id="D28D27_0" index="0" speed="11.18" length="65.60" shape="748.40,2232.80 748.40,2167.20"/>
    </edge>
    <edge id="D28E28" from="D28" to="E28" priority="-1">
        <lane id="D28E28_0" index="0" speed="11.18" length="242.00" shape="754.00,2238.40 996.00,2238.40"/>
    </edge>
    <edge id="D29C29" from="D29" to="C29" priority="-1">
        <lane id="D29C29_0" index="0" speed="11.18" length="235.60" shape="742.80,2321.60 507.20,2321.60"/>
    </edge>
    <edge id="D29D28" from="D29" to="D28" priority="-1">
        <lane id="D29D28_0" index="0" speed="11.18" length="72.00" shape="748.40,2316.00 748.40,2244.00"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="11.18" length="65.60" shape="748.40,152.80 748.40,87.20"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="11.18" length="242.00" shape="754.00,158.40 996.00,158.40"/>
    </edge>
    <edge id="D30C30" from="D30" to="C30" priority="-1">
        <lane id="D30C30_0" index="0" speed="11.18" length="235.60" shape="742.80,2401.60 507.20,2401.60"/>
    </edge>
    <edge id="D30D29" from="D30" to="D29" priority="-1">
        <lane id="D30D29_0" index="0" speed="11.18" length="65.60" shape="748.40,2392.80 748.40,2327.20"/>
    </edge>
    <edge id="D30E30" from="D30" to="E30" priority="-1">
        <lane id="D30E30_0" index="0" speed="11.18" length="242.00" shape="754.00,2398.40 996.00,2398.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="11.18" length="235.60" shape="742.80,241.60 507.20,241.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="11.18" length="72.00" shape="748.40,236.00 748.40,164.00"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="11.18" length="65.60" shape="748.40,312.80 748.40,247.20"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="11.18" length="242.00" shape="754.00,318.40 996.00,318.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="11.18" length="235.60" shape="742.80,401.60 507.20,401.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="11.18" length="72.00" shape="748.40,396.00 748.40,324.00"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="11.18" length="65.60" shape="748.40,472.80 748.40,407.20"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="11.18" length="242.00" shape="754.00,478.40 996.00,478.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="11.18" length="235.60" shape="742.80,561.60 507.20,561.60"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="11.18" length="72.00" shape="748.40,556.00 748.40,484.00"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="-1">
        <lane id="D8D7_0" index="0" speed="11.18" length="65.60" shape="748.40,632.80 748.40,567.20"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="-1">
        <lane id="D8E8_0" index="0" speed="11.18" length="242.00" shape="754.00,638.40 996.00,638.40"/>
    </edge>
    <edge id="D9C9" from="D9" to="C9" priority="-1">
        <lane id="D9C9_0" index="0" speed="11.18" length="235.60" shape="742.80,721.60 507.20,721.60"/>
    </edge>
    <edge id="D9D8" from="D9" to="D8" priority="-1">
        <lane id="D9D8_0" index="0" speed="11.18" length="72.00" shape="748.40,716.00 748.40,644.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="11.18" length="242.00" shape="996.00,1.60 754.00,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="11.18" length="68.80" shape="1001.60,7.20 1001.60,76.00"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="11.18" length="235.60" shape="1007.20,-1.60 1242.80,-1.60"/>
    </edge>
    <edge id="E10D10" from="E10" to="D10" priority="-1">
        <lane id="E10D10_0" index="0" speed="11.18" length="242.00" shape="996.00,801.60 754.00,801.60"/>
    </edge>
    <edge id="E10E11" from="E10" to="E11" priority="-1">
        <lane id="E10E11_0" index="0" speed="11.18" length="68.80" shape="1001.60,807.20 1001.60,876.00"/>
    </edge>
    <edge id="E10F10" from="E10" to="F10" priority="-1">
        <lane id="E10F10_0" index="0" speed="11.18" length="235.60" shape="1007.20,798.40 1242.80,798.40"/>
    </edge>
    <edge id="E11D11" from="E11" to="D11" priority="-1">
        <lane id="E11D11_0" index="0" speed="11.18" length="242.00" shape="996.00,881.60 754.00,881.60"/>
    </edge>
    <edge id="E11E12" from="E11" to="E12" priority="-1">
        <lane id="E11E12_0" index="0" speed="11.18" length="65.60" shape="1001.60,887.20 1001.60,952.80"/>
    </edge>
    <edge id="E12E13" from="E12" to="E13" priority="-1">
        <lane id="E12E13_0" index="0" speed="11.18" length="72.00" shape="1001.60,964.00 1001.60,1036.00"/>
    </edge>
    <edge id="E12F12" from="E12" to="F12" priority="-1">
        <lane id="E12F12_0" index="0" speed="11.18" length="235.60" shape="1007.20,958.40 1242.80,958.40"/>
    </edge>
    <edge id="E13D13" from="E13" to="D13" priority="-1">
        <lane id="E13D13_0" index="0" speed="11.18" length="242.00" shape="996.00,1041.60 754.00,1041.60"/>
    </edge>
    <edge id="E13E14" from="E13" to="E14" priority="-1">
        <lane id="E13E14_0" index="0" speed="11.18" length="65.60" shape="1001.60,1047.20 1001.60,1112.80"/>
    </edge>
    <edge id="E14E15" from="E14" to="E15" priority="-1">
        <lane id="E14E15_0" index="0" speed="11.18" length="72.00" shape="1001.60,1124.00 1001.60,1196.00"/>
    </edge>
    <edge id="E14F14" from="E14" to="F14" priority="-1">
        <lane id="E14F14_0" index="0" speed="11.18" length="235.60" shape="1007.20,1118.40 1242.80,1118.40"/>
    </edge>
    <edge id="E15D15" from="E15" to="D15" priority="-1">
        <lane id="E15D15_0" index="0" speed="11.18" length="242.00" shape="996.00,1201.60 754.00,1201.60"/>
    </edge>
    <edge id="E15E16" from="E15" to="E16" priority="-1">
        <lane id="E15E16_0" index="0" speed="11.18" length="65.60" shape="1001.60,1207.20 1001.60,1272.80"/>
    </edge>
    <edge id="E16E17" from="E16" to="E17" priority="-1">
        <lane id="E16E17_0" index="0" speed="11.18" length="72.00" shape="1001.60,1284.00 1001.60,1356.00"/>
    </edge>
    <edge id="E16F16" from="E16" to="F16" priority="-1">
        <lane id="E16F16_0" index="0" speed="11.18" length="235.60" shape="1007.20,1278.40 1242.80,1278.40"/>
    </edge>
    <edge id="E17D17" from="E17" to="D17" priority="-1">
        <lane id="E17D17_0" index="0" speed="11.18" length="242.00" shape="996.00,1361.60 754.00,1361.60"/>
    </edge>
    <edge id="E17E18" from="E17" to="E18" priority="-1">
        <lane id="E17E18_0" index="0" speed="11.18" length="65.60" shape="1001.60,1367.20 1001.60,1432.80"/>
    </edge>
    <edge id="E18E19" from="E18" to="E19" priority="-1">
        <lane id="E18E19_0" index="0" speed="11.18" length="72.00" shape="1001.60,1444.00 1001.60,1516.00"/>
    </edge>
    <edge id="E18F18" from="E18" to="F18" priority="-1">
        <lane id="E18F18_0" index="0" speed="11.18" length="235.60" shape="1007.20,1438.40 1242.80,1438.40"/>
    </edge>
    <edge id="E19D19" from="E19" to="D19" priority="-1">
        <lane id="E19D19_0" index="0" speed="11.18" length="242.00" shape="996.00,1521.60 754.00,1521.60"/>
    </edge>
    <edge id="E19E20" from="E19" to="E20" priority="-1">
        <lane id="E19E20_0" index="0" speed="11.18" length="65.60" shape="1001.60,1527.20 1001.60,1592.80"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="11.18" length="242.00" shape="996.00,81.60 754.00,81.60"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="11.18" length="65.60" shape="1001.60,87.20 1001.60,152.80"/>
    </edge>
    <edge id="E20D20" from="E20" to="D20" priority="-1">
        <lane id="E20D20_0" index="0" speed="11.18" length="242.00" shape="996.00,1601.60 754.00,1601.60"/>
    </edge>
    <edge id="E20E21" from="E20" to="E21" priority="-1">
        <lane id="E20E21_0" index="0" speed="11.18" length="68.80" shape="1001.60,1607.20 1001.60,1676.00"/>
    </edge>
    <edge id="E20F20" from="E20" to="F20" priority="-1">
        <lane id="E20F20_0" index="0" speed="11.18" length="235.60" shape="1007.20,1598.40 1242.80,1598.40"/>
    </edge>
    <edge id="E21D21" from="E21" to="D21" priority="-1">
        <lane id="E21D21_0" index="0" speed="11.18" length="242.00" shape="996.00,1681.60 754.00,1681.60"/>
    </edge>
    <edge id="E21E22" from="E21" to="E22" priority="-1">
        <lane id="E21E22_0" index="0" speed="11.18" length="65.60" shape="1001.60,1687.20 1001.60,1752.80"/>
    </edge>
    <edge id="E22E23" from="E22" to="E23" priority="-1">
        <lane id="E22E23_0" index="0" speed="11.18" length="72.00" shape="1001.60,1764.00 1001.60,1836.00"/>
    </edge>
    <edge id="E22F22" from="E22" to="F22" priority="-1">
        <lane id="E22F22_0" index="0" speed="11.18" length="235.60" shape="1007.20,1758.40 1242.80,1758.40"/>
    </edge>
    <edge id="E23D23" from="E23" to="D23" priority="-1">
        <lane id="E23D23_0" index="0" speed="11.18" length="242.00" shape="996.00,1841.60 754.00,1841.60"/>
    </edge>
    <edge id="E23E24" from="E23" to="E24" priority="-1">
        <lane id="E23E24_0" index="0" speed="11.18" length="65.60" shape="1001.60,1847.20 1001.60,1912.80"/>
    </edge>
    <edge id="E24E25" from="E24" to="E25" priority="-1">
        <lane id="E24E25_0" index="0" speed="11.18" length="72.00" shape="1001.60,1924.00 1001.60,1996.00"/>
    </edge>
    <edge id="E24F24" from="E24" to="F24" priority="-1">
        <lane id="E24F24_0" index="0" speed="11.18" length="235.60" shape="1007.20,1918.40 1242.80,1918.40"/>
    </edge>
    <edge id="E25D25" from="E25" to="D25" priority="-1">
        <lane id="E25D25_0" index="0" speed="11.18" length="242.00" shape="996.00,2001.60 754.00,2001.60"/>
    </edge>
    <edge id="E25E26" from="E25" to="E26" priority="-1">
        <lane id="E25E26_0" index="0" speed="11.18" length="65.60" shape="1001.60,2007.20 1001.60,2072.80"/>
    </edge>
    <edge id="E26E27" from="E26" to="E27" priority="-1">
        <lane id="E26E27_0" index="0" speed="11.18" length="72.00" shape="1001.60,2084.00 1001.60,2156.00"/>
    </edge>
    <edge id="E26F26" from="E26" to="F26" priority="-1">
        <lane id="E26F26_0" index="0" speed="11.18" length="235.60" shape="1007.20,2078.40 1242.80,2078.40"/>
    </edge>
    <edge id="E27D27" from="E27" to="D27" priority="-1">
        <lane id="E27D27_0" index="0" speed="11.18" length="242.00" shape="996.00,2161.60 754.00,2161.60"/>
    </edge>
    <edge id="E27E28" from="E27" to="E28" priority="-1">
        <lane id="E27E28_0" index="0" speed="11.18" length="65.60" shape="1001.60,2167.20 1001.60,2232.80"/>
    </edge>
    <edge id="E28E29" from="E28" to="E29" priority="-1">
        <lane id="E28E29_0" index="0" speed="11.18" length="72.00" shape="1001.60,2244.00 1001.60,2316.00"/>
    </edge>
    <edge id="E28F28" from="E28" to="F28" priority="-1">
        <lane id="E28F28_0" index="0" speed="11.18" length="235.60" shape="1007.20,2238.40 1242.80,2238.40"/>
    </edge>
    <edge id="E29D29" from="E29" to="D29" priority="-1">
        <lane id="E29D29_0" index="0" speed="11.18" length="242.00" shape="996.00,2321.60 754.00,2321.60"/>
    </edge>
    <edge id="E29E30" from="E29" to="E30" priority="-1">
        <lane id="E29E30_0" index="0" speed="11.18" length="65.60" shape="1001.60,2327.20 1001.60,2392.80"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="11.18" length="72.00" shape="1001.60,164.00 1001.60,236.00"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="11.18" length="235.60" shape="1007.20,158.40 1242.80,158.40"/>
    </edge>
    <edge id="E30D30" from="E30" to="D30" priority="-1">
        <lane id="E30D30_0" index="0" speed="11.18" length="242.00" shape="996.00,2401.60 754.00,2401.60"/>
    </edge>
    <edge id="E30F30" from="E30" to="F30" priority="-1">
        <lane id="E30F30_0" index="0" speed="11.18" length="235.60" shape="1007.20,2398.40 1242.80,2398.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="11.18" length="242.00" shape="996.00,241.60 754.00,241.60"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="11.18" length="65.60" shape="1001.60,247.20 1001.60,312.80"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="11.18" length="72.00" shape="1001.60,324.00 1001.60,396.00"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="11.18" length="235.60" shape="1007.20,318.40 1242.80,318.40"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="11.18" length="242.00" shape="996.00,401.60 754.00,401.60"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="11.18" length="65.60" shape="1001.60,407.20 1001.60,472.80"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="11.18" length="72.00" shape="1001.60,484.00 1001.60,556.00"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="11.18" length="235.60" shape="1007.20,478.40 1242.80,478.40"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="11.18" length="242.00" shape="996.00,561.60 754.00,561.60"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="-1">
        <lane id="E7E8_0" index="0" speed="11.18" length="65.60" shape="1001.60,567.20 1001.60,632.80"/>
    </edge>
    <edge id="E8E9" from="E8" to="E9" priority="-1">
        <lane id="E8E9_0" index="0" speed="11.18" length="72.00" shape="1001.60,644.00 1001.60,716.00"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="-1">
        <lane id="E8F8_0" index="0" speed="11.18" length="235.60" shape="1007.20,638.40 1242.80,638.40"/>
    </edge>
    <edge id="E9D9" from="E9" to="D9" priority="-1">
        <lane id="E9D9_0" index="0" speed="11.18" length="242.00" shape="996.00,721.60 754.00,721.60"/>
    </edge>
    <edge id="E9E10" from="E9" to="E10" priority="-1">
        <lane id="E9E10_0" index="0" speed="11.18" length="65.60" shape="1001.60,727.20 1001.60,792.80"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="11.18" length="235.60" shape="1242.80,1.60 1007.20,1.60"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="-1">
        <lane id="F0G0_0" index="0" speed="11.18" length="242.00" shape="1254.00,-1.60 1496.00,-1.60"/>
    </edge>
    <edge id="F10E10" from="F10" to="E10" priority="-1">
        <lane id="F10E10_0" index="0" speed="11.18" length="235.60" shape="1242.80,801.60 1007.20,801.60"/>
    </edge>
    <edge id="F10F9" from="F10" to="F9" priority="-1">
        <lane id="F10F9_0" index="0" speed="11.18" length="65.60" shape="1248.40,792.80 1248.40,727.20"/>
    </edge>
    <edge id="F10G10" from="F10" to="G10" priority="-1">
        <lane id="F10G10_0" index="0" speed="11.18" length="242.00" shape="1254.00,798.40 1496.00,798.40"/>
    </edge>
    <edge id="F11E11" from="F11" to="E11" priority="-1">
        <lane id="F11E11_0" index="0" speed="11.18" length="235.60" shape="1242.80,881.60 1007.20,881.60"/>
    </edge>
    <edge id="F11F10" from="F11" to="F10" priority="-1">
        <lane id="F11F10_0" index="0" speed="11.18" length="68.80" shape="1248.40,876.00 1248.40,807.20"/>
    </edge>
    <edge id="F12F11" from="F12" to="F11" priority="-1">
        <lane id="F12F11_0" index="0" speed="11.18" length="65.60" shape="1248.40,952.80 1248.40,887.20"/>
    </edge>
    <edge id="F12G12" from="F12" to="G12" priority="-1">
        <lane id="F12G12_0" index="0" speed="11.18" length="242.00" shape="1254.00,958.40 1496.00,958.40"/>
    </edge>
    <edge id="F13E13" from="F13" to="E13" priority="-1">
        <lane id="F13E13_0" index="0" speed="11.18" length="235.60" shape="1242.80,1041.60 1007.20,1041.60"/>
    </edge>
    <edge id="F13F12" from="F13" to="F12" priority="-1">
        <lane id="F13F12_0" index="0" speed="11.18" length="72.00" shape="1248.40,1036.00 1248.40,964.00"/>
    </edge>
    <edge id="F14F13" from="F14" to="F13" priority="-1">
        <lane id="F14F13_0" index="0" speed="11.18" length="65.60" shape="1248.40,1112.80 1248.40,1047.20"/>
    </edge>
    <edge id="F14G14" from="F14" to="G14" priority="-1">
        <lane id="F14G14_0" index="0" speed="11.18" length="242.00" shape="1254.00,1118.40 1496.00,1118.40"/>
    </edge>
    <edge id="F15E15" from="F15" to="E15" priority="-1">
        <lane id="F15E15_0" index="0" speed="11.18" length="235.60" shape="1242.80,1201.60 1007.20,1201.60"/>
    </edge>
    <edge id="F15F14" from="F15" to="F14" priority="-1">
        <lane id="F15F14_0" index="0" speed="11.18" length="72.00" shape="1248.40,1196.00 1248.40,1124.00"/>
    </edge>
    <edge id="F16F15" from="F16" to="F15" priority="-1">
        <lane id="F16F15_0" index="0" speed="11.18" length="65.60" shape="1248.40,1272.80 1248.40,1207.20"/>
    </edge>
    <edge id="F16G16" from="F16" to="G16" priority="-1">
        <lane id="F16G16_0" index="0" speed="11.18" length="242.00" shape="1254.00,1278.40 1496.00,1278.40"/>
    </edge>
    <edge id="F17E17" from="F17" to="E17" priority="-1">
        <lane id="F17E17_0" index="0" speed="11.18" length="235.60" shape="1242.80,1361.60 1007.20,1361.60"/>
    </edge>
    <edge id="F17F16" from="F17" to="F16" priority="-1">
        <lane id="F17F16_0" index="0" speed="11.18" length="72.00" shape="1248.40,1356.00 1248.40,1284.00"/>
    </edge>
    <edge id="F18F17" from="F18" to="F17" priority="-1">
        <lane id="F18F17_0" index="0" speed="11.18" length="65.60" shape="1248.40,1432.80 1248.40,1367.20"/>
    </edge>
    <edge id="F18G18" from="F18" to="G18" priority="-1">
        <lane id="F18G18_0" index="0" speed="11.18" length="242.00" shape="1254.00,1438.40 1496.00,1438.40"/>
    </edge>
    <edge id="F19E19" from="F19" to="E19" priority="-1">
        <lane id="F19E19_0" index="0" speed="11.18" length="235.60" shape="1242.80,1521.60 1007.20,1521.60"/>
    </edge>
    <edge id="F19F18" from="F19" to="F18" priority="-1">
        <lane id="F19F18_0" index="0" speed="11.18" length="72.00" shape="1248.40,1516.00 1248.40,1444.00"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="11.18" length="235.60" shape="1242.80,81.60 1007.20,81.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="11.18" length="68.80" shape="1248.40,76.00 1248.40,7.20"/>
    </edge>
    <edge id="F20E20" from="F20" to="E20" priority="-1">
        <lane id="F20E20_0" index="0" speed="11.18" length="235.60" shape="1242.80,1601.60 1007.20,1601.60"/>
    </edge>
    <edge id="F20F19" from="F20" to="F19" priority="-1">
        <lane id="F20F19_0" index="0" speed="11.18" length="65.60" shape="1248.40,1592.80 1248.40,1527.20"/>
    </edge>
    <edge id="F20G20" from="F20" to="G20" priority="-1">
        <lane id="F20G20_0" index="0" speed="11.18" length="242.00" shape="1254.00,1598.40 1496.00,1598.40"/>
    </edge>
    <edge id="F21E21" from="F21" to="E21" priority="-1">
        <lane id="F21E21_0" index="0" speed="11.18" length="235.60" shape="1242.80,1681.60 1007.20,1681.60"/>
    </edge>
    <edge id="F21F20" from="F21" to="F20" priority="-1">
        <lane id="F21F20_0" index="0" speed="11.18" length="68.80" shape="1248.40,1676.00 1248.40,1607.20"/>
    </edge>
    <edge id="F22F21" from="F22" to="F21" priority="-1">
        <lane id="F22F21_0" index="0" speed="11.18" length="65.60" shape="1248.40,1752.80 1248.40,1687.20"/>
    </edge>
    <edge id="F22G22" from="F22" to="G22" priority="-1">
        <lane id="F22G22_0" index="0" speed="11.18" length="242.00" shape="1254.00,1758.40 1496.00,1758.40"/>
    </edge>
    <edge id="F23E23" from="F23" to="E23" priority="-1">
        <lane id="F23E23_0" index="0" speed="11.18" length="235.60" shape="1242.80,1841.60 1007.20,1841.60"/>
    </edge>
    <edge id="F23F22" from="F23" to="F22" priority="-1">
        <lane id="F23F22_0" index="0" speed="11.18" length="72.00" shape="1248.40,1836.00 1248.40,1764.00"/>
    </edge>
    <edge id="F24F23" from="F24" to="F23" priority="-1">
        <lane id="F24F23_0" index="0" speed="11.18" length="65.60" shape="1248.40,1912.80 1248.40,1847.20"/>
    </edge>
    <edge id="F24G24" from="F24" to="G24" priority="-1">
        <lane id="F24G24_0" index="0" speed="11.18" length="242.00" shape="1254.00,1918.40 1496.00,1918.40"/>
    </edge>
    <edge id="F25E25" from="F25" to="E25" priority="-1">
        <lane id="F25E25_0" index="0" speed="11.18" length="235.60" shape="1242.80,2001.60 1007.20,2001.60"/>
    </edge>
    <edge id="F25F24" from="F25" to="F24" priority="-1">
        <lane id="F25F24_0" index="0" speed="11.18" length="72.00" shape="1248.40,1996.00 1248.40,1924.00"/>
    </edge>
    <edge id="F26F25" from="F26" to="F25" priority="-1">
        <lane id="F26F25_0" index="0" speed="11.18" length="65.60" shape="1248.40,2072.80 1248.40,2007.20"/>
    </edge>
    <edge id="F26G26" from="F26" to="G26" priority="-1">
        <lane id="F26G26_0" index="0" speed="11.18" length="242.00" shape="1254.00,2078.40 1496.00,2078.40"/>
    </edge>
    <edge id="F27E27" from="F27" to="E27" priority="-1">
        <lane id="F27E27_0" index="0" speed="11.18" length="235.60" shape="1242.80,2161.60 1007.20,2161.60"/>
    </edge>
    <edge id="F27F26" from="F27" to="F26" priority="-1">
        <lane id="F27F26_0" index="0" speed="11.18" length="72.00" shape="1248.40,2156.00 1248.40,2084.00"/>
    </edge>
    <edge id="F28F27" from="F28" to="F27" priority="-1">
        <lane id="F28F27_0" index="0" speed="11.18" length="65.60" shape="1248.40,2232.80 1248.40,2167.20"/>
    </edge>
    <edge id="F28G28" from="F28" to="G28" priority="-1">
        <lane id="F28G28_0" index="0" speed="11.18" length="242.00" shape="1254.00,2238.40 1496.00,2238.40"/>
    </edge>
    <edge id="F29E29" from="F29" to="E29" priority="-1">
        <lane id="F29E29_0" index="0" speed="11.18" length="235.60" shape="1242.80,2321.60 1007.20,2321.60"/>
    </edge>
    <edge id="F29F28" from="F29" to="F28" priority="-1">
        <lane id="F29F28_0" index="0" speed="11.18" length="72.00" shape="1248.40,2316.00 1248.40,2244.00"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="11.18" length="65.60" shape="1248.40,152.80 1248.40,87.20"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="-1">
        <lane id="F2G2_0" index="0" speed="11.18" length="242.00" shape="1254.00,158.40 1496.00,158.40"/>
    </edge>
    <edge id="F30E30" from="F30" to="E30" priority="-1">
        <lane id="F30E30_0" index="0" speed="11.18" length="235.60" shape="1242.80,2401.60 1007.20,2401.60"/>
    </edge>
    <edge id="F30F29" from="F30" to="F29" priority="-1">
        <lane id="F30F29_0" index="0" speed="11.18" length="65.60" shape="1248.40,2392.80 1248.40,2327.20"/>
    </edge>
    <edge id="F30G30" from="F30" to="G30" priority="-1">
        <lane id="F30G30_0" index="0" speed="11.18" length="242.00" shape="1254.00,2398.40 1496.00,2398.40"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="11.18" length="235.60" shape="1242.80,241.60 1007.20,241.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="11.18" length="72.00" shape="1248.40,236.00 1248.40,164.00"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="11.18" length="65.60" shape="1248.40,312.80 1248.40,247.20"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="-1">
        <lane id="F4G4_0" index="0" speed="11.18" length="242.00" shape="1254.00,318.40 1496.00,318.40"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="11.18" length="235.60" shape="1242.80,401.60 1007.20,401.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="11.18" length="72.00" shape="1248.40,396.00 1248.40,324.00"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="11.18" length="65.60" shape="1248.40,472.80 1248.40,407.20"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="-1">
        <lane id="F6G6_0" index="0" speed="11.18" length="242.00" shape="1254.00,478.40 1496.00,478.40"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="11.18" length="235.60" shape="1242.80,561.60 1007.20,561.60"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="11.18" length="72.00" shape="1248.40,556.00 1248.40,484.00"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="-1">
        <lane id="F8F7_0" index="0" speed="11.18" length="65.60" shape="1248.40,632.80 1248.40,567.20"/>
    </edge>
    <edge id="F8G8" from="F8" to="G8" priority="-1">
        <lane id="F8G8_0" index="0" speed="11.18" length="242.00" shape="1254.00,638.40 1496.00,638.40"/>
    </edge>
    <edge id="F9E9" from="F9" to="E9" priority="-1">
        <lane id="F9E9_0" index="0" speed="11.18" length="235.60" shape="1242.80,721.60 1007.20,721.60"/>
    </edge>
    <edge id="F9F8" from="F9" to="F8" priority="-1">
        <lane id="F9F8_0" index="0" speed="11.18" length="72.00" shape="1248.40,716.00 1248.40,644.00"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="-1">
        <lane id="G0F0_0" index="0" speed="11.18" length="242.00" shape="1496.00,1.60 1254.00,1.60"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="-1">
        <lane id="G0G1_0" index="0" speed="11.18" length="68.80" shape="1501.60,7.20 1501.60,76.00"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="-1">
        <lane id="G0H0_0" index="0" speed="11.18" length="235.60" shape="1507.20,-1.60 1742.80,-1.60"/>
    </edge>
    <edge id="G10F10" from="G10" to="F10" priority="-1">
        <lane id="G10F10_0" index="0" speed="11.18" length="242.00" shape="1496.00,801.60 1254.00,801.60"/>
    </edge>
    <edge id="G10G11" from="G10" to="G11" priority="-1">
        <lane id="G10G11_0" index="0" speed="11.18" length="68.80" shape="1501.60,807.20 1501.60,876.00"/>
    </edge>
    <edge id="G10H10" from="G10" to="H10" priority="-1">
        <lane id="G10H10_0" index="0" speed="11.18" length="235.60" shape="1507.20,798.40 1742.80,798.40"/>
    </edge>
    <edge id="G11F11" from="G11" to="F11" priority="-1">
        <lane id="G11F11_0" index="0" speed="11.18" length="242.00" shape="1496.00,881.60 1254.00,881.60"/>
    </edge>
    <edge id="G11G12" from="G11" to="G12" priority="-1">
        <lane id="G11G12_0" index="0" speed="11.18" length="65.60" shape="1501.60,887.20 1501.60,952.80"/>
    </edge>
    <edge id="G12G13" from="G12" to="G13" priority="-1">
        <lane id="G12G13_0" index="0" speed="11.18" length="72.00" shape="1501.60,964.00 1501.60,1036.00"/>
    </edge>
    <edge id="G12H12" from="G12" to="H12" priority="-1">
        <lane id="G12H12_0" index="0" speed="11.18" length="235.60" shape="1507.20,958.40 1742.80,958.40"/>
    </edge>
    <edge id="G13F13" from="G13" to="F13" priority="-1">
        <lane id="G13F13_0" index="0" speed="11.18" length="242.00" shape="1496.00,1041.60 1254.00,1041.60"/>
    </edge>
    <edge id="G13G14" from="G13" to="G14" priority="-1">
        <lane id="G13G14_0" index="0" speed="11.18" length="65.60" shape="1501.60,1047.20 1501.60,1112.80"/>
    </edge>
    <edge id="G14G15" from="G14" to="G15" priority="-1">
        <lane id="G14G15_0" index="0" speed="11.18" length="72.00" shape="1501.60,1124.00 1501.60,1196.00"/>
    </edge>
    <edge id="G14H14" from="G14" to="H14" priority="-1">
        <lane id="G14H14_0" index="0" speed="11.18" length="235.60" shape="1507.20,1118.40 1742.80,1118.40"/>
    </edge>
    <edge id="G15F15" from="G15" to="F15" priority="-1">
        <lane id="G15F15_0" index="0" speed="11.18" length="242.00" shape="1496.00,1201.60 1254.00,1201.60"/>
    </edge>
    <edge id="G15G16" from="G15" to="G16" priority="-1">
        <lane id="G15G16_0" index="0" speed="11.18" length="65.60" shape="1501.60,1207.20 1501.60,1272.80"/>
    </edge>
    <edge id="G16G17" from="G16" to="G17" priority="-1">
        <lane id="G16G17_0" index="0" speed="11.18" length="72.00" shape="1501.60,1284.00 1501.60,1356.00"/>
    </edge>
    <edge id="G16H16" from="G16" to="H16" priority="-1">
        <lane id="G16H16_0" index="0" speed="11.18" length="235.60" shape="1507.20,1278.40 1742.80,1278.40"/>
    </edge>
    <edge id="G17F17" from="G17" to="F17" priority="-1">
        <lane id="G17F17_0" index="0" speed="11.18" length="242.00" shape="1496.00,1361.60 1254.00,1361.60"/>
    </edge>
    <edge id="G17G18" from="G17" to="G18" priority="-1">
        <lane id="G17G18_0" index="0" speed="11.18" length="65.60" shape="1501.60,1367.20 1501.60,1432.80"/>
    </edge>
    <edge id="G18G19" from="G18" to="G19" priority="-1">
        <lane id="G18G19_0" index="0" speed="11.18" length="72.00" shape="1501.60,1444.00 1501.60,1516.00"/>
    </edge>
    <edge id="G18H18" from="G18" to="H18" priority="-1">
        <lane id="G18H18_0" index="0" speed="11.18" length="235.60" shape="1507.20,1438.40 1742.80,1438.40"/>
    </edge>
    <edge id="G19F19" from="G19" to="F19" priority="-1">
        <lane id="G19F19_0" index="0" speed="11.18" length="242.00" shape="1496.00,1521.60 1254.00,1521.60"/>
    </edge>
    <edge id="G19G20" from="G19" to="G20" priority="-1">
        <lane id="G19G20_0" index="0" speed="11.18" length="65.60" shape="1501.60,1527.20 1501.60,1592.80"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="-1">
        <lane id="G1F1_0" index="0" speed="11.18" length="242.00" shape="1496.00,81.60 1254.00,81.60"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="-1">
        <lane id="G1G2_0" index="0" speed="11.18" length="65.60" shape="1501.60,87.20 1501.60,152.80"/>
    </edge>
    <edge id="G20F20" from="G20" to="F20" priority="-1">
        <lane id="G20F20_0" index="0" speed="11.18" length="242.00" shape="1496.00,1601.60 1254.00,1601.60"/>
    </edge>
    <edge id="G20G21" from="G20" to="G21" priority="-1">
        <lane id="G20G21_0" index="0" speed="11.18" length="68.80" shape="1501.60,1607.20 1501.60,1676.00"/>
    </edge>
    <edge id="G20H20" from="G20" to="H20" priority="-1">
        <lane id="G20H20_0" index="0" speed="11.18" length="235.60" shape="1507.20,1598.40 1742.80,1598.40"/>
    </edge>
    <edge id="G21F21" from="G21" to="F21" priority="-1">
        <lane id="G21F21_0" index="0" speed="11.18" length="242.00" shape="1496.00,1681.60 1254.00,1681.60"/>
    </edge>
    <edge id="G21G22" from="G21" to="G22" priority="-1">
        <lane id="G21G22_0" index="0" speed="11.18" length="65.60" shape="1501.60,1687.20 1501.60,1752.80"/>
    </edge>
    <edge id="G22G23" from="G22" to="G23" priority="-1">
        <lane id="G22G23_0" index="0" speed="11.18" length="72.00" shape="1501.60,1764.00 1501.60,1836.00"/>
    </edge>
    <edge id="G22H22" from="G22" to="H22" priority="-1">
        <lane id="G22H22_0" index="0" speed="11.18" length="235.60" shape="1507.20,1758.40 1742.80,1758.40"/>
    </edge>
    <edge id="G23F23" from="G23" to="F23" priority="-1">
        <lane id="G23F23_0" index="0" speed="11.18" length="242.00" shape="1496.00,1841.60 1254.00,1841.60"/>
    </edge>
    <edge id="G23G24" from="G23" to="G24" priority="-1">
        <lane id="G23G24_0" index="0" speed="11.18" length="65.60" shape="1501.60,1847.20 1501.60,1912.80"/>
    </edge>
    <edge id="G24G25" from="G24" to="G25" priority="-1">
        <lane id="G24G25_0" index="0" speed="11.18" length="72.00" shape="1501.60,1924.00 1501.60,1996.00"/>
    </edge>
    <edge id="G24H24" from="G24" to="H24" priority="-1">
        <lane id="G24H24_0" index="0" speed="11.18" length="235.60" shape="1507.20,1918.40 1742.80,1918.40"/>
    </edge>
    <edge id="G25F25" from="G25" to="F25" priority="-1">
        <lane id="G25F25_0" index="0" speed="11.18" length="242.00" shape="1496.00,2001.60 1254.00,2001.60"/>
    </edge>
    <edge id="G25G26" from="G25" to="G26" priority="-1">
        <lane id="G25G26_0" index="0" speed="11.18" length="65.60" shape="1501.60,2007.20 1501.60,2072.80"/>
    </edge>
    <edge id="G26G27" from="G26" to="G27" priority="-1">
        <lane id="G26G27_0" index="0" speed="11.18" length="72.00" shape="1501.60,2084.00 1501.60,2156.00"/>
    </edge>
    <edge id="G26H26" from="G26" to="H26" priority="-1">
        <lane id="G26H26_0" index="0" speed="11.18" length="235.60" shape="1507.20,2078.40 1742.80,2078.40"/>
    </edge>
    <edge id="G27F27" from="G27" to="F27" priority="-1">
        <lane id="G27F27_0" index="0" speed="11.18" length="242.00" shape="1496.00,2161.60 1254.00,2161.60"/>
    </edge>
    <edge id="G27G28" from="G27" to="G28" priority="-1">
        <lane id="G27G28_0" index="0" speed="11.18" length="65.60" shape="1501.60,2167.20 1501.60,2232.80"/>
    </edge>
    <edge id="G28G29" from="G28" to="G29" priority="-1">
        <lane id="G28G29_0" index="0" speed="11.18" length="72.00" shape="1501.60,2244.00 1501.60,2316.00"/>
    </edge>
    <edge id="G28H28" from="G28" to="H28" priority="-1">
        <lane id="G28H28_0" index="0" speed="11.18" length="235.60" shape="1507.20,2238.40 1742.80,2238.40"/>
    </edge>
    <edge id="G29F29" from="G29" to="F29" priority="-1">
        <lane id="G29F29_0" index="0" speed="11.18" length="242.00" shape="1496.00,2321.60 1254.00,2321.60"/>
    </edge>
    <edge id="G29G30" from="G29" to="G30" priority="-1">
        <lane id="G29G30_0" index="0" speed="11.18" length="65.60" shape="1501.60,2327.20 1501.60,2392.80"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="-1">
        <lane id="G2G3_0" index="0" speed="11.18" length="72.00" shape="1501.60,164.00 1501.60,236.00"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="-1">
        <lane id="G2H2_0" index="0" speed="11.18" length="235.60" shape="1507.20,158.40 1742.80,158.40"/>
    </edge>
    <edge id="G30F30" from="G30" to="F30" priority="-1">
        <lane id="G30F30_0" index="0" speed="11.18" length="242.00" shape="1496.00,2401.60 1254.00,2401.60"/>
    </edge>
    <edge id="G30H30" from="G30" to="H30" priority="-1">
        <lane id="G30H30_0" index="0" speed="11.18" length="235.60" shape="1507.20,2398.40 1742.80,2398.40"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="-1">
        <lane id="G3F3_0" index="0" speed="11.18" length="242.00" shape="1496.00,241.60 1254.00,241.60"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="-1">
        <lane id="G3G4_0" index="0" speed="11.18" length="65.60" shape="1501.60,247.20 1501.60,312.80"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="-1">
        <lane id="G4G5_0" index="0" speed="11.18" length="72.00" shape="1501.60,324.00 1501.60,396.00"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="-1">
        <lane id="G4H4_0" index="0" speed="11.18" length="235.60" shape="1507.20,318.40 1742.80,318.40"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="-1">
        <lane id="G5F5_0" index="0" speed="11.18" length="242.00" shape="1496.00,401.60 1254.00,401.60"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="-1">
        <lane id="G5G6_0" index="0" speed="11.18" length="65.60" shape="1501.60,407.20 1501.60,472.80"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="-1">
        <lane id="G6G7_0" index="0" speed="11.18" length="72.00" shape="1501.60,484.00 1501.60,556.00"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="-1">
        <lane id="G6H6_0" index="0" speed="11.18" length="235.60" shape="1507.20,478.40 1742.80,478.40"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="-1">
        <lane id="G7F7_0" index="0" speed="11.18" length="242.00" shape="1496.00,561.60 1254.00,561.60"/>
    </edge>
    <edge id="G7G8" from="G7" to="G8" priority="-1">
        <lane id="G7G8_0" index="0" speed="11.18" length="65.60" shape="1501.60,567.20 1501.60,632.80"/>
    </edge>
    <edge id="G8G9" from="G8" to="G9" priority="-1">
        <lane id="G8G9_0" index="0" speed="11.18" length="72.00" shape="1501.60,644.00 1501.60,716.00"/>
    </edge>
    <edge id="G8H8" from="G8" to="H8" priority="-1">
        <lane id="G8H8_0" index="0" speed="11.18" length="235.60" shape="1507.20,638.40 1742.80,638.40"/>
    </edge>
    <edge id="G9F9" from="G9" to="F9" priority="-1">
        <lane id="G9F9_0" index="0" speed="11.18" length="242.00" shape="1496.00,721.60 1254.00,721.60"/>
    </edge>
    <edge id="G9G10" from="G9" to="G10" priority="-1">
        <lane id="G9G10_0" index="0" speed="11.18" length="65.60" shape="1501.60,727.20 1501.60,792.80"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="-1">
        <lane id="H0G0_0" index="0" speed="11.18" length="235.60" shape="1742.80,1.60 1507.20,1.60"/>
    </edge>
    <edge id="H0I0" from="H0" to="I0" priority="-1">
        <lane id="H0I0_0" index="0" speed="11.18" length="246.00" shape="1754.00,-1.60 2000.00,-1.60"/>
    </edge>
    <edge id="H10G10" from="H10" to="G10" priority="-1">
        <lane id="H10G10_0" index="0" speed="11.18" length="235.60" shape="1742.80,801.60 1507.20,801.60"/>
    </edge>
    <edge id="H10H9" from="H10" to="H9" priority="-1">
        <lane id="H10H9_0" index="0" speed="11.18" length="65.60" shape="1748.40,792.80 1748.40,727.20"/>
    </edge>
    <edge id="H10I10" from="H10" to="I10" priority="-1">
        <lane id="H10I10_0" index="0" speed="11.18" length="244.50" shape="1754.00,798.40 1998.50,798.40"/>
    </edge>
    <edge id="H11G11" from="H11" to="G11" priority="-1">
        <lane id="H11G11_0" index="0" speed="11.18" length="235.60" shape="1742.80,881.60 1507.20,881.60"/>
    </edge>
    <edge id="H11H10" from="H11" to="H10" priority="-1">
        <lane id="H11H10_0" index="0" speed="11.18" length="68.80" shape="1748.40,876.00 1748.40,807.20"/>
    </edge>
    <edge id="H12H11" from="H12" to="H11" priority="-1">
        <lane id="H12H11_0" index="0" speed="11.18" length="65.60" shape="1748.40,952.80 1748.40,887.20"/>
    </edge>
    <edge id="H12I12" from="H12" to="I12" priority="-1">
        <lane id="H12I12_0" index="0" speed="11.18" length="242.00" shape="1754.00,958.40 1996.00,958.40"/>
    </edge>
    <edge id="H13G13" from="H13" to="G13" priority="-1">
        <lane id="H13G13_0" index="0" speed="11.18" length="235.60" shape="1742.80,1041.60 1507.20,1041.60"/>
    </edge>
    <edge id="H13H12" from="H13" to="H12" priority="-1">
        <lane id="H13H12_0" index="0" speed="11.18" length="72.00" shape="1748.40,1036.00 1748.40,964.00"/>
    </edge>
    <edge id="H14H13" from="H14" to="H13" priority="-1">
        <lane id="H14H13_0" index="0" speed="11.18" length="65.60" shape="1748.40,1112.80 1748.40,1047.20"/>
    </edge>
    <edge id="H14I14" from="H14" to="I14" priority="-1">
        <lane id="H14I14_0" index="0" speed="11.18" length="242.00" shape="1754.00,1118.40 1996.00,1118.40"/>
    </edge>
    <edge id="H15G15" from="H15" to="G15" priority="-1">
        <lane id="H15G15_0" index="0" speed="11.18" length="235.60" shape="1742.80,1201.60 1507.20,1201.60"/>
    </edge>
    <edge id="H15H14" from="H15" to="H14" priority="-1">
        <lane id="H15H14_0" index="0" speed="11.18" length="72.00" shape="1748.40,1196.00 1748.40,1124.00"/>
    </edge>
    <edge id="H16H15" from="H16" to="H15" priority="-1">
        <lane id="H16H15_0" index="0" speed="11.18" length="65.60" shape="1748.40,1272.80 1748.40,1207.20"/>
    </edge>
    <edge id="H16I16" from="H16" to="I16" priority="-1">
        <lane id="H16I16_0" index="0" speed="11.18" length="242.00" shape="1754.00,1278.40 1996.00,1278.40"/>
    </edge>
    <edge id="H17G17" from="H17" to="G17" priority="-1">
        <lane id="H17G17_0" index="0" speed="11.18" length="235.60" shape="1742.80,1361.60 1507.20,1361.60"/>
    </edge>
    <edge id="H17H16" from="H17" to="H16" priority="-1">
        <lane id="H17H16_0" index="0" speed="11.18" length="72.00" shape="1748.40,1356.00 1748.40,1284.00"/>
    </edge>
    <edge id="H18H17" from="H18" to="H17" priority="-1">
        <lane id="H18H17_0" index="0" speed="11.18" length="65.60" shape="1748.40,1432.80 1748.40,1367.20"/>
    </edge>
    <edge id="H18I18" from="H18" to="I18" priority="-1">
        <lane id="H18I18_0" index="0" speed="11.18" length="242.00" shape="1754.00,1438.40 1996.00,1438.40"/>
    </edge>
    <edge id="H19G19" from="H19" to="G19" priority="-1">
        <lane id="H19G19_0" index="0" speed="11.18" length="235.60" shape="1742.80,1521.60 1507.20,1521.60"/>
    </edge>
    <edge id="H19H18" from="H19" to="H18" priority="-1">
        <lane id="H19H18_0" index="0" speed="11.18" length="72.00" shape="1748.40,1516.00 1748.40,1444.00"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="-1">
        <lane id="H1G1_0" index="0" speed="11.18" length="235.60" shape="1742.80,81.60 1507.20,81.60"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="-1">
        <lane id="H1H0_0" index="0" speed="11.18" length="68.80" shape="1748.40,76.00 1748.40,7.20"/>
    </edge>
    <edge id="H20G20" from="H20" to="G20" priority="-1">
        <lane id="H20G20_0" index="0" speed="11.18" length="235.60" shape="1742.80,1601.60 1507.20,1601.60"/>
    </edge>
    <edge id="H20H19" from="H20" to="H19" priority="-1">
        <lane id="H20H19_0" index="0" speed="11.18" length="65.60" shape="1748.40,1592.80 1748.40,1527.20"/>
    </edge>
    <edge id="H20I20" from="H20" to="I20" priority="-1">
        <lane id="H20I20_0" index="0" speed="11.18" length="244.50" shape="1754.00,1598.40 1998.50,1598.40"/>
    </edge>
    <edge id="H21G21" from="H21" to="G21" priority="-1">
        <lane id="H21G21_0" index="0" speed="11.18" length="235.60" shape="1742.80,1681.60 1507.20,1681.60"/>
    </edge>
    <edge id="H21H20" from="H21" to="H20" priority="-1">
        <lane id="H21H20_0" index="0" speed="11.18" length="68.80" shape="1748.40,1676.00 1748.40,1607.20"/>
    </edge>
    <edge id="H22H21" from="H22" to="H21" priority="-1">
        <lane id="H22H21_0" index="0" speed="11.18" length="65.60" shape="1748.40,1752.80 1748.40,1687.20"/>
    </edge>
    <edge id="H22I22" from="H22" to="I22" priority="-1">
        <lane id="H22I22_0" index="0" speed="11.18" length="242.00" shape="1754.00,1758.40 1996.00,1758.40"/>
    </edge>
    <edge id="H23G23" from="H23" to="G23" priority="-1">
        <lane id="H23G23_0" index="0" speed="11.18" length="235.60" shape="1742.80,1841.60 1507.20,1841.60"/>
    </edge>
    <edge id="H23H22" from="H23" to="H22" priority="-1">
        <lane id="H23H22_0" index="0" speed="11.18" length="72.00" shape="1748.40,1836.00 1748.40,1764.00"/>
    </edge>
    <edge id="H24H23" from="H24" to="H23" priority="-1">
        <lane id="H24H23_0" index="0" speed="11.18" length="65.60" shape="1748.40,1912.80 1748.40,1847.20"/>
    </edge>
    <edge id="H24I24" from="H24" to="I24" priority="-1">
        <lane id="H24I24_0" index="0" speed="11.18" length="242.00" shape="1754.00,1918.40 1996.00,1918.40"/>
    </edge>
    <edge id="H25G25" from="H25" to="G25" priority="-1">
        <lane id="H25G25_0" index="0" speed="11.18" length="235.60" shape="1742.80,2001.60 1507.20,2001.60"/>
    </edge>
    <edge id="H25H24" from="H25" to="H24" priority="-1">
        <lane id="H25H24_0" index="0" speed="11.18" length="72.00" shape="1748.40,1996.00 1748.40,1924.00"/>
    </edge>
    <edge id="H26H25" from="H26" to="H25" priority="-1">
        <lane id="H26H25_0" index="0" speed="11.18" length="65.60" shape="1748.40,2072.80 1748.40,2007.20"/>
    </edge>
    <edge id="H26I26" from="H26" to="I26" priority="-1">
        <lane id="H26I26_0" index="0" speed="11.18" length="242.00" shape="1754.00,2078.40 1996.00,2078.40"/>
    </edge>
    <edge id="H27G27" from="H27" to="G27" priority="-1">
        <lane id="H27G27_0" index="0" speed="11.18" length="235.60" shape="1742.80,2161.60 1507.20,2161.60"/>
    </edge>
    <edge id="H27H26" from="H27" to="H26" priority="-1">
        <lane id="H27H26_0" index="0" speed="11.18" length="72.00" shape="1748.40,2156.00 1748.40,2084.00"/>
    </edge>
    <edge id="H28H27" from="H28" to="H27" priority="-1">
        <lane id="H28H27_0" index="0" speed="11.18" length="65.60" shape="1748.40,2232.80 1748.40,2167.20"/>
    </edge>
    <edge id="H28I28" from="H28" to="I28" priority="-1">
        <lane id="H28I28_0" index="0" speed="11.18" length="242.00" shape="1754.00,2238.40 1996.00,2238.40"/>
    </edge>
    <edge id="H29G29" from="H29" to="G29" priority="-1">
        <lane id="H29G29_0" index="0" speed="11.18" length="235.60" shape="1742.80,2321.60 1507.20,2321.60"/>
    </edge>
    <edge id="H29H28" from="H29" to="H28" priority="-1">
        <lane id="H29H28_0" index="0" speed="11.18" length="72.00" shape="1748.40,2316.00 1748.40,2244.00"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="-1">
        <lane id="H2H1_0" index="0" speed="11.18" length="65.60" shape="1748.40,152.80 1748.40,87.20"/>
    </edge>
    <edge id="H2I2" from="H2" to="I2" priority="-1">
        <lane id="H2I2_0" index="0" speed="11.18" length="242.00" shape="1754.00,158.40 1996.00,158.40"/>
    </edge>
    <edge id="H30G30" from="H30" to="G30" priority="-1">
        <lane id="H30G30_0" index="0" speed="11.18" length="235.60" shape="1742.80,2401.60 1507.20,2401.60"/>
    </edge>
    <edge id="H30H29" from="H30" to="H29" priority="-1">
        <lane id="H30H29_0" index="0" speed="11.18" length="65.60" shape="1748.40,2392.80 1748.40,2327.20"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="-1">
        <lane id="H3G3_0" index="0" speed="11.18" length="235.60" shape="1742.80,241.60 1507.20,241.60"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="-1">
        <lane id="H3H2_0" index="0" speed="11.18" length="72.00" shape="1748.40,236.00 1748.40,164.00"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="-1">
        <lane id="H4H3_0" index="0" speed="11.18" length="65.60" shape="1748.40,312.80 1748.40,247.20"/>
    </edge>
    <edge id="H4I4" from="H4" to="I4" priority="-1">
        <lane id="H4I4_0" index="0" speed="11.18" length="242.00" shape="1754.00,318.40 1996.00,318.40"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="-1">
        <lane id="H5G5_0" index="0" speed="11.18" length="235.60" shape="1742.80,401.60 1507.20,401.60"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="-1">
        <lane id="H5H4_0" index="0" speed="11.18" length="72.00" shape="1748.40,396.00 1748.40,324.00"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="-1">
        <lane id="H6H5_0" index="0" speed="11.18" length="65.60" shape="1748.40,472.80 1748.40,407.20"/>
    </edge>
    <edge id="H6I6" from="H6" to="I6" priority="-1">
        <lane id="H6I6_0" index="0" speed="11.18" length="242.00" shape="1754.00,478.40 1996.00,478.40"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="-1">
        <lane id="H7G7_0" index="0" speed="11.18" length="235.60" shape="1742.80,561.60 1507.20,561.60"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="-1">
        <lane id="H7H6_0" index="0" speed="11.18" length="72.00" shape="1748.40,556.00 1748.40,484.00"/>
    </edge>
    <edge id="H8H7" from="H8" to="H7" priority="-1">
        <lane id="H8H7_0" index="0" speed="11.18" length="65.60" shape="1748.40,632.80 1748.40,567.20"/>
    </edge>
    <edge id="H8I8" from="H8" to="I8" priority="-1">
        <lane id="H8I8_0" index="0" speed="11.18" length="242.00" shape="1754.00,638.40 1996.00,638.40"/>
    </edge>
    <edge id="H9G9" from="H9" to="G9" priority="-1">
        <lane id="H9G9_0" index="0" speed="11.18" length="235.60" shape="1742.80,721.60 1507.20,721.60"/>
    </edge>
    <edge id="H9H8" from="H9" to="H8" priority="-1">
        <lane id="H9H8_0" index="0" speed="11.18" length="72.00" shape="1748.40,716.00 1748.40,644.00"/>
    </edge>
    <edge id="I0I1" from="I0" to="I1" priority="-1">
        <lane id="I0I1_0" index="0" speed="11.18" length="76.00" shape="2001.60,0.00 2001.60,76.00"/>
    </edge>
    <edge id="I10H10" from="I10" to="H10" priority="-1">
        <lane id="I10H10_0" index="0" speed="11.18" length="244.50" shape="1998.50,801.60 1754.00,801.60"/>
    </edge>
    <edge id="I10I11" from="I10" to="I11" priority="-1">
        <lane id="I10I11_0" index="0" speed="11.18" length="71.30" shape="2001.60,804.70 2001.60,876.00"/>
    </edge>
    <edge id="I11H11" from="I11" to="H11" priority="-1">
        <lane id="I11H11_0" index="0" speed="11.18" length="242.00" shape="1996.00,881.60 1754.00,881.60"/>
    </edge>
    <edge id="I11I12" from="I11" to="I12" priority="-1">
        <lane id="I11I12_0" index="0" speed="11.18" length="65.60" shape="2001.60,887.20 2001.60,952.80"/>
    </edge>
    <edge id="I12I13" from="I12" to="I13" priority="-1">
        <lane id="I12I13_0" index="0" speed="11.18" length="72.00" shape="2001.60,964.00 2001.60,1036.00"/>
    </edge>
    <edge id="I13H13" from="I13" to="H13" priority="-1">
        <lane id="I13H13_0" index="0" speed="11.18" length="242.00" shape="1996.00,1041.60 1754.00,1041.60"/>
    </edge>
    <edge id="I13I14" from="I13" to="I14" priority="-1">
        <lane id="I13I14_0" index="0" speed="11.18" length="65.60" shape="2001.60,1047.20 2001.60,1112.80"/>
    </edge>
    <edge id="I14I15" from="I14" to="I15" priority="-1">
        <lane id="I14I15_0" index="0" speed="11.18" length="72.00" shape="2001.60,1124.00 2001.60,1196.00"/>
    </edge>
    <edge id="I15H15" from="I15" to="H15" priority="-1">
        <lane id="I15H15_0" index="0" speed="11.18" length="242.00" shape="1996.00,1201.60 1754.00,1201.60"/>
    </edge>
    <edge id="I15I16" from="I15" to="I16" priority="-1">
        <lane id="I15I16_0" index="0" speed="11.18" length="65.60" shape="2001.60,1207.20 2001.60,1272.80"/>
    </edge>
    <edge id="I16I17" from="I16" to="I17" priority="-1">
        <lane id="I16I17_0" index="0" speed="11.18" length="72.00" shape="2001.60,1284.00 2001.60,1356.00"/>
    </edge>
    <edge id="I17H17" from="I17" to="H17" priority="-1">
        <lane id="I17H17_0" index="0" speed="11.18" length="242.00" shape="1996.00,1361.60 1754.00,1361.60"/>
    </edge>
    <edge id="I17I18" from="I17" to="I18" priority="-1">
        <lane id="I17I18_0" index="0" speed="11.18" length="65.60" shape="2001.60,1367.20 2001.60,1432.80"/>
    </edge>
    <edge id="I18I19" from="I18" to="I19" priority="-1">
        <lane id="I18I19_0" index="0" speed="11.18" length="72.00" shape="2001.60,1444.00 2001.60,1516.00"/>
    </edge>
    <edge id="I19H19" from="I19" to="H19" priority="-1">
        <lane id="I19H19_0" index="0" speed="11.18" length="242.00" shape="1996.00,1521.60 1754.00,1521.60"/>
    </edge>
    <edge id="I19I20" from="I19" to="I20" priority="-1">
        <lane id="I19I20_0" index="0" speed="11.18" length="68.10" shape="2001.60,1527.20 2001.60,1595.30"/>
    </edge>
    <edge id="I1H1" from="I1" to="H1" priority="-1">
        <lane id="I1H1_0" index="0" speed="11.18" length="242.00" shape="1996.00,81.60 1754.00,81.60"/>
    </edge>
    <edge id="I1I2" from="I1" to="I2" priority="-1">
        <lane id="I1I2_0" index="0" speed="11.18" length="65.60" shape="2001.60,87.20 2001.60,152.80"/>
    </edge>
    <edge id="I20H20" from="I20" to="H20" priority="-1">
        <lane id="I20H20_0" index="0" speed="11.18" length="244.50" shape="1998.50,1601.60 1754.00,1601.60"/>
    </edge>
    <edge id="I20I21" from="I20" to="I21" priority="-1">
        <lane id="I20I21_0" index="0" speed="11.18" length="71.30" shape="2001.60,1604.70 2001.60,1676.00"/>
    </edge>
    <edge id="I21H21" from="I21" to="H21" priority="-1">
        <lane id="I21H21_0" index="0" speed="11.18" length="242.00" shape="1996.00,1681.60 1754.00,1681.60"/>
    </edge>
    <edge id="I21I22" from="I21" to="I22" priority="-1">
        <lane id="I21I22_0" index="0" speed="11.18" length="65.60" shape="2001.60,1687.20 2001.60,1752.80"/>
    </edge>
    <edge id="I22I23" from="I22" to="I23" priority="-1">
        <lane id="I22I23_0" index="0" speed="11.18" length="72.00" shape="2001.60,1764.00 2001.60,1836.00"/>
    </edge>
    <edge id="I23H23" from="I23" to="H23" priority="-1">
        <lane id="I23H23_0" index="0" speed="11.18" length="242.00" shape="1996.00,1841.60 1754.00,1841.60"/>
    </edge>
    <edge id="I23I24" from="I23" to="I24" priority="-1">
        <lane id="I23I24_0" index="0" speed="11.18" length="65.60" shape="2001.60,1847.20 2001.60,1912.80"/>
    </edge>
    <edge id="I24I25" from="I24" to="I25" priority="-1">
        <lane id="I24I25_0" index="0" speed="11.18" length="72.00" shape="2001.60,1924.00 2001.60,1996.00"/>
    </edge>
    <edge id="I25H25" from="I25" to="H25" priority="-1">
        <lane id="I25H25_0" index="0" speed="11.18" length="242.00" shape="1996.00,2001.60 1754.00,2001.60"/>
    </edge>
    <edge id="I25I26" from="I25" to="I26" priority="-1">
        <lane id="I25I26_0" index="0" speed="11.18" length="65.60" shape="2001.60,2007.20 2001.60,2072.80"/>
    </edge>
    <edge id="I26I27" from="I26" to="I27" priority="-1">
        <lane id="I26I27_0" index="0" speed="11.18" length="72.00" shape="2001.60,2084.00 2001.60,2156.00"/>
    </edge>
    <edge id="I27H27" from="I27" to="H27" priority="-1">
        <lane id="I27H27_0" index="0" speed="11.18" length="242.00" shape="1996.00,2161.60 1754.00,2161.60"/>
    </edge>
    <edge id="I27I28" from="I27" to="I28" priority="-1">
        <lane id="I27I28_0" index="0" speed="11.18" length="65.60" shape="2001.60,2167.20 2001.60,2232.80"/>
    </edge>
    <edge id="I28I29" from="I28" to="I29" priority="-1">
        <lane id="I28I29_0" index="0" speed="11.18" length="72.00" shape="2001.60,2244.00 2001.60,2316.00"/>
    </edge>
    <edge id="I29H29" from="I29" to="H29" priority="-1">
        <lane id="I29H29_0" index="0" speed="11.18" length="242.00" shape="1996.00,2321.60 1754.00,2321.60"/>
    </edge>
    <edge id="I29I30" from="I29" to="I30" priority="-1">
        <lane id="I29I30_0" index="0" speed="11.18" length="72.80" shape="2001.60,2327.20 2001.60,2400.00"/>
    </edge>
    <edge id="I2I3" from="I2" to="I3" priority="-1">
        <lane id="I2I3_0" index="0" speed="11.18" length="72.00" shape="2001.60,164.00 2001.60,236.00"/>
    </edge>
    <edge id="I30H30" from="I30" to="H30" priority="-1">
        <lane id="I30H30_0" index="0" speed="11.18" length="246.00" shape="2000.00,2401.60 1754.00,2401.60"/>
    </edge>
    <edge id="I3H3" from="I3" to="H3" priority="-1">
        <lane id="I3H3_0" index="0" speed="11.18" length="242.00" shape="1996.00,241.60 1754.00,241.60"/>
    </edge>
    <edge id="I3I4" from="I3" to="I4" priority="-1">
        <lane id="I3I4_0" index="0" speed="11.18" length="65.60" shape="2001.60,247.20 2001.60,312.80"/>
    </edge>
    <edge id="I4I5" from="I4" to="I5" priority="-1">
        <lane id="I4I5_0" index="0" speed="11.18" length="72.00" shape="2001.60,324.00 2001.60,396.00"/>
    </edge>
    <edge id="I5H5" from="I5" to="H5" priority="-1">
        <lane id="I5H5_0" index="0" speed="11.18" length="242.00" shape="1996.00,401.60 1754.00,401.60"/>
    </edge>
    <edge id="I5I6" from="I5" to="I6" priority="-1">
        <lane id="I5I6_0" index="0" speed="11.18" length="65.60" shape="2001.60,407.20 2001.60,472.80"/>
    </edge>
    <edge id="I6I7" from="I6" to="I7" priority="-1">
        <lane id="I6I7_0" index="0" speed="11.18" length="72.00" shape="2001.60,484.00 2001.60,556.00"/>
    </edge>
    <edge id="I7H7" from="I7" to="H7" priority="-1">
        <lane id="I7H7_0" index="0" speed="11.18" length="242.00" shape="1996.00,561.60 1754.00,561.60"/>
    </edge>
    <edge id="I7I8" from="I7" to="I8" priority="-1">
        <lane id="I7I8_0" index="0" speed="11.18" length="65.60" shape="2001.60,567.20 2001.60,632.80"/>
    </edge>
    <edge id="I8I9" from="I8" to="I9" priority="-1">
        <lane id="I8I9_0" index="0" speed="11.18" length="72.00" shape="2001.60,644.00 2001.60,716.00"/>
    </edge>
    <edge id="I9H9" from="I9" to="H9" priority="-1">
        <lane id="I9H9_0" index="0" speed="11.18" length="242.00" shape="1996.00,721.60 1754.00,721.60"/>
    </edge>
    <edge id="I9I10" from="I9" to="I10" priority="-1">
        <lane id="I9I10_0" index="0" speed="11.18" length="68.10" shape="2001.60,727.20 2001.60,795.30"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="B0A0_0" intLanes=":A0_0_0" shape="0.00,3.20 3.20,3.20 3.20,0.00 1.42,0.36 0.80,0.80 0.36,1.42 0.09,2.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="80.00" incLanes="B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_1_0" shape="0.00,87.20 3.20,87.20 3.64,84.98 4.20,84.20 4.98,83.64 5.98,83.31 7.20,83.20 7.20,80.00 4.98,79.56 4.20,79.00 3.64,78.22 3.31,77.22 3.20,76.00 0.00,76.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A10" type="priority" x="0.00" y="800.00" incLanes="B10A10_0 A9A10_0" intLanes=":A10_0_0 :A10_1_0 :A10_2_0" shape="0.00,807.20 3.20,807.20 3.64,804.98 4.20,804.20 4.98,803.64 5.98,803.31 7.20,803.20 7.20,796.80 4.98,796.36 4.20,795.80 3.64,795.02 3.31,794.02 3.20,792.80 0.00,792.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="A11" type="priority" x="0.00" y="880.00" incLanes="B11A11_0 A10A11_0" intLanes=":A11_0_0 :A11_1_0" shape="0.00,887.20 3.20,887.20 3.64,884.98 4.20,884.20 4.98,883.64 5.98,883.31 7.20,883.20 7.20,880.00 4.98,879.56 4.20,879.00 3.64,878.22 3.31,877.22 3.20,876.00 0.00,876.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A12" type="priority" x="0.00" y="960.00" incLanes="A11A12_0" intLanes=":A12_0_0 :A12_1_0" shape="0.00,964.00 3.20,964.00 3.64,961.78 4.20,961.00 4.98,960.44 5.98,960.11 7.20,960.00 7.20,956.80 4.98,956.36 4.20,955.80 3.64,955.02 3.31,954.02 3.20,952.80 0.00,952.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A13" type="priority" x="0.00" y="1040.00" incLanes="B13A13_0 A12A13_0" intLanes=":A13_0_0 :A13_1_0" shape="0.00,1047.20 3.20,1047.20 3.64,1044.98 4.20,1044.20 4.98,1043.64 5.98,1043.31 7.20,1043.20 7.20,1040.00 4.98,1039.56 4.20,1039.00 3.64,1038.22 3.31,1037.22 3.20,1036.00 0.00,1036.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A14" type="priority" x="0.00" y="1120.00" incLanes="A13A14_0" intLanes=":A14_0_0 :A14_1_0" shape="0.00,1124.00 3.20,1124.00 3.64,1121.78 4.20,1121.00 4.98,1120.44 5.98,1120.11 7.20,1120.00 7.20,1116.80 4.98,1116.36 4.20,1115.80 3.64,1115.02 3.31,1114.02 3.20,1112.80 0.00,1112.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A15" type="priority" x="0.00" y="1200.00" incLanes="B15A15_0 A14A15_0" intLanes=":A15_0_0 :A15_1_0" shape="0.00,1207.20 3.20,1207.20 3.64,1204.98 4.20,1204.20 4.98,1203.64 5.98,1203.31 7.20,1203.20 7.20,1200.00 4.98,1199.56 4.20,1199.00 3.64,1198.22 3.31,1197.22 3.20,1196.00 0.00,1196.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A16" type="priority" x="0.00" y="1280.00" incLanes="A15A16_0" intLanes=":A16_0_0 :A16_1_0" shape="0.00,1284.00 3.20,1284.00 3.64,1281.78 4.20,1281.00 4.98,1280.44 5.98,1280.11 7.20,1280.00 7.20,1276.80 4.98,1276.36 4.20,1275.80 3.64,1275.02 3.31,1274.02 3.20,1272.80 0.00,1272.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A17" type="priority" x="0.00" y="1360.00" incLanes="B17A17_0 A16A17_0" intLanes=":A17_0_0 :A17_1_0" shape="0.00,1367.20 3.20,1367.20 3.64,1364.98 4.20,1364.20 4.98,1363.64 5.98,1363.31 7.20,1363.20 7.20,1360.00 4.98,1359.56 4.20,1359.00 3.64,1358.22 3.31,1357.22 3.20,1356.00 0.00,1356.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A18" type="priority" x="0.00" y="1440.00" incLanes="A17A18_0" intLanes=":A18_0_0 :A18_1_0" shape="0.00,1444.00 3.20,1444.00 3.64,1441.78 4.20,1441.00 4.98,1440.44 5.98,1440.11 7.20,1440.00 7.20,1436.80 4.98,1436.36 4.20,1435.80 3.64,1435.02 3.31,1434.02 3.20,1432.80 0.00,1432.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A19" type="priority" x="0.00" y="1520.00" incLanes="B19A19_0 A18A19_0" intLanes=":A19_0_0 :A19_1_0" shape="0.00,1527.20 3.20,1527.20 3.64,1524.98 4.20,1524.20 4.98,1523.64 5.98,1523.31 7.20,1523.20 7.20,1520.00 4.98,1519.56 4.20,1519.00 3.64,1518.22 3.31,1517.22 3.20,1516.00 0.00,1516.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="160.00" incLanes="A1A2_0" intLanes=":A2_0_0 :A2_1_0" shape="0.00,164.00 3.20,164.00 3.64,161.78 4.20,161.00 4.98,160.44 5.98,160.11 7.20,160.00 7.20,156.80 4.98,156.36 4.20,155.80 3.64,155.02 3.31,154.02 3.20,152.80 0.00,152.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A20" type="priority" x="0.00" y="1600.00" incLanes="B20A20_0 A19A20_0" intLanes=":A20_0_0 :A20_1_0 :A20_2_0" shape="0.00,1607.20 3.20,1607.20 3.64,1604.98 4.20,1604.20 4.98,1603.64 5.98,1603.31 7.20,1603.20 7.20,1596.80 4.98,1596.36 4.20,1595.80 3.64,1595.02 3.31,1594.02 3.20,1592.80 0.00,1592.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="A21" type="priority" x="0.00" y="1680.00" incLanes="B21A21_0 A20A21_0" intLanes=":A21_0_0 :A21_1_0" shape="0.00,1687.20 3.20,1687.20 3.64,1684.98 4.20,1684.20 4.98,1683.64 5.98,1683.31 7.20,1683.20 7.20,1680.00 4.98,1679.56 4.20,1679.00 3.64,1678.22 3.31,1677.22 3.20,1676.00 0.00,1676.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A22" type="priority" x="0.00" y="1760.00" incLanes="A21A22_0" intLanes=":A22_0_0 :A22_1_0" shape="0.00,1764.00 3.20,1764.00 3.64,1761.78 4.20,1761.00 4.98,1760.44 5.98,1760.11 7.20,1760.00 7.20,1756.80 4.98,1756.36 4.20,1755.80 3.64,1755.02 3.31,1754.02 3.20,1752.80 0.00,1752.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A23" type="priority" x="0.00" y="1840.00" incLanes="B23A23_0 A22A23_0" intLanes=":A23_0_0 :A23_1_0" shape="0.00,1847.20 3.20,1847.20 3.64,1844.98 4.20,1844.20 4.98,1843.64 5.98,1843.31 7.20,1843.20 7.20,1840.00 4.98,1839.56 4.20,1839.00 3.64,1838.22 3.31,1837.22 3.20,1836.00 0.00,1836.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A24" type="priority" x="0.00" y="1920.00" incLanes="A23A24_0" intLanes=":A24_0_0 :A24_1_0" shape="0.00,1924.00 3.20,1924.00 3.64,1921.78 4.20,1921.00 4.98,1920.44 5.98,1920.11 7.20,1920.00 7.20,1916.80 4.98,1916.36 4.20,1915.80 3.64,1915.02 3.31,1914.02 3.20,1912.80 0.00,1912.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A25" type="priority" x="0.00" y="2000.00" incLanes="B25A25_0 A24A25_0" intLanes=":A25_0_0 :A25_1_0" shape="0.00,2007.20 3.20,2007.20 3.64,2004.98 4.20,2004.20 4.98,2003.64 5.98,2003.31 7.20,2003.20 7.20,2000.00 4.98,1999.56 4.20,1999.00 3.64,1998.22 3.31,1997.22 3.20,1996.00 0.00,1996.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A26" type="priority" x="0.00" y="2080.00" incLanes="A25A26_0" intLanes=":A26_0_0 :A26_1_0" shape="0.00,2084.00 3.20,2084.00 3.64,2081.78 4.20,2081.00 4.98,2080.44 5.98,2080.11 7.20,2080.00 7.20,2076.80 4.98,2076.36 4.20,2075.80 3.64,2075.02 3.31,2074.02 3.20,2072.80 0.00,2072.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A27" type="priority" x="0.00" y="2160.00" incLanes="B27A27_0 A26A27_0" intLanes=":A27_0_0 :A27_1_0" shape="0.00,2167.20 3.20,2167.20 3.64,2164.98 4.20,2164.20 4.98,2163.64 5.98,2163.31 7.20,2163.20 7.20,2160.00 4.98,2159.56 4.20,2159.00 3.64,2158.22 3.31,2157.22 3.20,2156.00 0.00,2156.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A28" type="priority" x="0.00" y="2240.00" incLanes="A27A28_0" intLanes=":A28_0_0 :A28_1_0" shape="0.00,2244.00 3.20,2244.00 3.64,2241.78 4.20,2241.00 4.98,2240.44 5.98,2240.11 7.20,2240.00 7.20,2236.80 4.98,2236.36 4.20,2235.80 3.64,2235.02 3.31,2234.02 3.20,2232.80 0.00,2232.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A29" type="priority" x="0.00" y="2320.00" incLanes="B29A29_0 A28A29_0" intLanes=":A29_0_0 :A29_1_0" shape="0.00,2327.20 3.20,2327.20 3.64,2324.98 4.20,2324.20 4.98,2323.64 5.98,2323.31 7.20,2323.20 7.20,2320.00 4.98,2319.56 4.20,2319.00 3.64,2318.22 3.31,2317.22 3.20,2316.00 0.00,2316.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="240.00" incLanes="B3A3_0 A2A3_0" intLanes=":A3_0_0 :A3_1_0" shape="0.00,247.20 3.20,247.20 3.64,244.98 4.20,244.20 4.98,243.64 5.98,243.31 7.20,243.20 7.20,240.00 4.98,239.56 4.20,239.00 3.64,238.22 3.31,237.22 3.20,236.00 0.00,236.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A30" type="priority" x="0.00" y="2400.00" incLanes="A29A30_0" intLanes=":A30_0_0" shape="3.20,2400.00 3.20,2396.80 0.00,2396.80 0.36,2398.58 0.80,2399.20 1.42,2399.64 2.22,2399.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="0.00" y="320.00" incLanes="A3A4_0" intLanes=":A4_0_0 :A4_1_0" shape="0.00,324.00 3.20,324.00 3.64,321.78 4.20,321.00 4.98,320.44 5.98,320.11 7.20,320.00 7.20,316.80 4.98,316.36 4.20,315.80 3.64,315.02 3.31,314.02 3.20,312.80 0.00,312.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A5" type="priority" x="0.00" y="400.00" incLanes="B5A5_0 A4A5_0" intLanes=":A5_0_0 :A5_1_0" shape="0.00,407.20 3.20,407.20 3.64,404.98 4.20,404.20 4.98,403.64 5.98,403.31 7.20,403.20 7.20,400.00 4.98,399.56 4.20,399.00 3.64,398.22 3.31,397.22 3.20,396.00 0.00,396.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A6" type="priority" x="0.00" y="480.00" incLanes="A5A6_0" intLanes=":A6_0_0 :A6_1_0" shape="0.00,484.00 3.20,484.00 3.64,481.78 4.20,481.00 4.98,480.44 5.98,480.11 7.20,480.00 7.20,476.80 4.98,476.36 4.20,475.80 3.64,475.02 3.31,474.02 3.20,472.80 0.00,472.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A7" type="priority" x="0.00" y="560.00" incLanes="B7A7_0 A6A7_0" intLanes=":A7_0_0 :A7_1_0" shape="0.00,567.20 3.20,567.20 3.64,564.98 4.20,564.20 4.98,563.64 5.98,563.31 7.20,563.20 7.20,560.00 4.98,559.56 4.20,559.00 3.64,558.22 3.31,557.22 3.20,556.00 0.00,556.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="A8" type="priority" x="0.00" y="640.00" incLanes="A7A8_0" intLanes=":A8_0_0 :A8_1_0" shape="0.00,644.00 3.20,644.00 3.64,641.78 4.20,641.00 4.98,640.44 5.98,640.11 7.20,640.00 7.20,636.80 4.98,636.36 4.20,635.80 3.64,635.02 3.31,634.02 3.20,632.80 0.00,632.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A9" type="priority" x="0.00" y="720.00" incLanes="B9A9_0 A8A9_0" intLanes=":A9_0_0 :A9_1_0" shape="0.00,727.20 3.20,727.20 3.64,724.98 4.20,724.20 4.98,723.64 5.98,723.31 7.20,723.20 7.20,720.00 4.98,719.56 4.20,719.00 3.64,718.22 3.31,717.22 3.20,716.00 0.00,716.00">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="250.00" y="0.00" incLanes="B1B0_0 C0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0" shape="246.80,7.20 250.00,7.20 250.44,4.98 251.00,4.20 251.78,3.64 252.78,3.31 254.00,3.20 254.00,-3.20 251.55,-2.96 249.80,-2.37 247.00,-0.83 245.25,-0.24 242.80,0.00 242.80,3.20 245.02,3.64 245.80,4.20 246.36,4.98 246.69,5.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="250.00" y="80.00" incLanes="B2B1_0 C1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_4_0" shape="246.80,87.20 250.00,87.20 250.44,84.98 251.00,84.20 251.78,83.64 252.78,83.31 254.00,83.20 254.00,80.00 251.78,79.56 251.00,79.00 250.44,78.22 250.11,77.22 250.00,76.00 246.80,76.00 246.36,78.22 245.80,79.00 245.02,79.56 244.02,79.89 242.80,80.00 242.80,83.20 245.02,83.64 245.80,84.20 246.36,84.98 246.69,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B10" type="priority" x="250.00" y="800.00" incLanes="B11B10_0 C10B10_0 A10B10_0" intLanes=":B10_0_0 :B10_1_0 :B10_2_0 :B10_3_0 :B10_7_0 :B10_5_0 :B10_6_0" shape="246.80,807.20 250.00,807.20 250.44,804.98 251.00,804.20 251.78,803.64 252.78,803.31 254.00,803.20 254.00,796.80 251.78,796.36 251.00,795.80 250.44,795.02 250.11,794.02 250.00,792.80 246.80,792.80 246.36,795.02 245.80,795.80 245.02,796.36 244.02,796.69 242.80,796.80 242.80,803.20 245.02,803.64 245.80,804.20 246.36,804.98 246.69,805.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="B11" type="priority" x="250.00" y="880.00" incLanes="B12B11_0 C11B11_0" intLanes=":B11_0_0 :B11_1_0 :B11_2_0 :B11_4_0" shape="246.80,887.20 250.00,887.20 250.44,884.98 251.00,884.20 251.78,883.64 252.78,883.31 254.00,883.20 254.00,880.00 251.78,879.56 251.00,879.00 250.44,878.22 250.11,877.22 250.00,876.00 246.80,876.00 246.36,878.22 245.80,879.00 245.02,879.56 244.02,879.89 242.80,880.00 242.80,883.20 245.02,883.64 245.80,884.20 246.36,884.98 246.69,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B12" type="priority" x="250.00" y="960.00" incLanes="B13B12_0 A12B12_0" intLanes=":B12_0_0 :B12_4_0 :B12_2_0 :B12_3_0" shape="246.80,964.00 250.00,964.00 250.44,961.78 251.00,961.00 251.78,960.44 252.78,960.11 254.00,960.00 254.00,956.80 251.78,956.36 251.00,955.80 250.44,955.02 250.11,954.02 250.00,952.80 246.80,952.80 246.36,955.02 245.80,955.80 245.02,956.36 244.02,956.69 242.80,956.80 242.80,960.00 245.02,960.44 245.80,961.00 246.36,961.78 246.69,962.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B13" type="priority" x="250.00" y="1040.00" incLanes="B14B13_0 C13B13_0" intLanes=":B13_0_0 :B13_1_0 :B13_2_0 :B13_4_0" shape="246.80,1047.20 250.00,1047.20 250.44,1044.98 251.00,1044.20 251.78,1043.64 252.78,1043.31 254.00,1043.20 254.00,1040.00 251.78,1039.56 251.00,1039.00 250.44,1038.22 250.11,1037.22 250.00,1036.00 246.80,1036.00 246.36,1038.22 245.80,1039.00 245.02,1039.56 244.02,1039.89 242.80,1040.00 242.80,1043.20 245.02,1043.64 245.80,1044.20 246.36,1044.98 246.69,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B14" type="priority" x="250.00" y="1120.00" incLanes="B15B14_0 A14B14_0" intLanes=":B14_0_0 :B14_4_0 :B14_2_0 :B14_3_0" shape="246.80,1124.00 250.00,1124.00 250.44,1121.78 251.00,1121.00 251.78,1120.44 252.78,1120.11 254.00,1120.00 254.00,1116.80 251.78,1116.36 251.00,1115.80 250.44,1115.02 250.11,1114.02 250.00,1112.80 246.80,1112.80 246.36,1115.02 245.80,1115.80 245.02,1116.36 244.02,1116.69 242.80,1116.80 242.80,1120.00 245.02,1120.44 245.80,1121.00 246.36,1121.78 246.69,1122.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B15" type="priority" x="250.00" y="1200.00" incLanes="B16B15_0 C15B15_0" intLanes=":B15_0_0 :B15_1_0 :B15_2_0 :B15_4_0" shape="246.80,1207.20 250.00,1207.20 250.44,1204.98 251.00,1204.20 251.78,1203.64 252.78,1203.31 254.00,1203.20 254.00,1200.00 251.78,1199.56 251.00,1199.00 250.44,1198.22 250.11,1197.22 250.00,1196.00 246.80,1196.00 246.36,1198.22 245.80,1199.00 245.02,1199.56 244.02,1199.89 242.80,1200.00 242.80,1203.20 245.02,1203.64 245.80,1204.20 246.36,1204.98 246.69,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B16" type="priority" x="250.00" y="1280.00" incLanes="B17B16_0 A16B16_0" intLanes=":B16_0_0 :B16_4_0 :B16_2_0 :B16_3_0" shape="246.80,1284.00 250.00,1284.00 250.44,1281.78 251.00,1281.00 251.78,1280.44 252.78,1280.11 254.00,1280.00 254.00,1276.80 251.78,1276.36 251.00,1275.80 250.44,1275.02 250.11,1274.02 250.00,1272.80 246.80,1272.80 246.36,1275.02 245.80,1275.80 245.02,1276.36 244.02,1276.69 242.80,1276.80 242.80,1280.00 245.02,1280.44 245.80,1281.00 246.36,1281.78 246.69,1282.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B17" type="priority" x="250.00" y="1360.00" incLanes="B18B17_0 C17B17_0" intLanes=":B17_0_0 :B17_1_0 :B17_2_0 :B17_4_0" shape="246.80,1367.20 250.00,1367.20 250.44,1364.98 251.00,1364.20 251.78,1363.64 252.78,1363.31 254.00,1363.20 254.00,1360.00 251.78,1359.56 251.00,1359.00 250.44,1358.22 250.11,1357.22 250.00,1356.00 246.80,1356.00 246.36,1358.22 245.80,1359.00 245.02,1359.56 244.02,1359.89 242.80,1360.00 242.80,1363.20 245.02,1363.64 245.80,1364.20 246.36,1364.98 246.69,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B18" type="priority" x="250.00" y="1440.00" incLanes="B19B18_0 A18B18_0" intLanes=":B18_0_0 :B18_4_0 :B18_2_0 :B18_3_0" shape="246.80,1444.00 250.00,1444.00 250.44,1441.78 251.00,1441.00 251.78,1440.44 252.78,1440.11 254.00,1440.00 254.00,1436.80 251.78,1436.36 251.00,1435.80 250.44,1435.02 250.11,1434.02 250.00,1432.80 246.80,1432.80 246.36,1435.02 245.80,1435.80 245.02,1436.36 244.02,1436.69 242.80,1436.80 242.80,1440.00 245.02,1440.44 245.80,1441.00 246.36,1441.78 246.69,1442.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B19" type="priority" x="250.00" y="1520.00" incLanes="B20B19_0 C19B19_0" intLanes=":B19_0_0 :B19_1_0 :B19_2_0 :B19_4_0" shape="246.80,1527.20 250.00,1527.20 250.44,1524.98 251.00,1524.20 251.78,1523.64 252.78,1523.31 254.00,1523.20 254.00,1520.00 251.78,1519.56 251.00,1519.00 250.44,1518.22 250.11,1517.22 250.00,1516.00 246.80,1516.00 246.36,1518.22 245.80,1519.00 245.02,1519.56 244.02,1519.89 242.80,1520.00 242.80,1523.20 245.02,1523.64 245.80,1524.20 246.36,1524.98 246.69,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B2" type="priority" x="250.00" y="160.00" incLanes="B3B2_0 A2B2_0" intLanes=":B2_0_0 :B2_4_0 :B2_2_0 :B2_3_0" shape="246.80,164.00 250.00,164.00 250.44,161.78 251.00,161.00 251.78,160.44 252.78,160.11 254.00,160.00 254.00,156.80 251.78,156.36 251.00,155.80 250.44,155.02 250.11,154.02 250.00,152.80 246.80,152.80 246.36,155.02 245.80,155.80 245.02,156.36 244.02,156.69 242.80,156.80 242.80,160.00 245.02,160.44 245.80,161.00 246.36,161.78 246.69,162.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B20" type="priority" x="250.00" y="1600.00" incLanes="B21B20_0 C20B20_0 A20B20_0" intLanes=":B20_0_0 :B20_1_0 :B20_2_0 :B20_3_0 :B20_7_0 :B20_5_0 :B20_6_0" shape="246.80,1607.20 250.00,1607.20 250.44,1604.98 251.00,1604.20 251.78,1603.64 252.78,1603.31 254.00,1603.20 254.00,1596.80 251.78,1596.36 251.00,1595.80 250.44,1595.02 250.11,1594.02 250.00,1592.80 246.80,1592.80 246.36,1595.02 245.80,1595.80 245.02,1596.36 244.02,1596.69 242.80,1596.80 242.80,1603.20 245.02,1603.64 245.80,1604.20 246.36,1604.98 246.69,1605.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="B21" type="priority" x="250.00" y="1680.00" incLanes="B22B21_0 C21B21_0" intLanes=":B21_0_0 :B21_1_0 :B21_2_0 :B21_4_0" shape="246.80,1687.20 250.00,1687.20 250.44,1684.98 251.00,1684.20 251.78,1683.64 252.78,1683.31 254.00,1683.20 254.00,1680.00 251.78,1679.56 251.00,1679.00 250.44,1678.22 250.11,1677.22 250.00,1676.00 246.80,1676.00 246.36,1678.22 245.80,1679.00 245.02,1679.56 244.02,1679.89 242.80,1680.00 242.80,1683.20 245.02,1683.64 245.80,1684.20 246.36,1684.98 246.69,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B22" type="priority" x="250.00" y="1760.00" incLanes="B23B22_0 A22B22_0" intLanes=":B22_0_0 :B22_4_0 :B22_2_0 :B22_3_0" shape="246.80,1764.00 250.00,1764.00 250.44,1761.78 251.00,1761.00 251.78,1760.44 252.78,1760.11 254.00,1760.00 254.00,1756.80 251.78,1756.36 251.00,1755.80 250.44,1755.02 250.11,1754.02 250.00,1752.80 246.80,1752.80 246.36,1755.02 245.80,1755.80 245.02,1756.36 244.02,1756.69 242.80,1756.80 242.80,1760.00 245.02,1760.44 245.80,1761.00 246.36,1761.78 246.69,1762.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B23" type="priority" x="250.00" y="1840.00" incLanes="B24B23_0 C23B23_0" intLanes=":B23_0_0 :B23_1_0 :B23_2_0 :B23_4_0" shape="246.80,1847.20 250.00,1847.20 250.44,1844.98 251.00,1844.20 251.78,1843.64 252.78,1843.31 254.00,1843.20 254.00,1840.00 251.78,1839.56 251.00,1839.00 250.44,1838.22 250.11,1837.22 250.00,1836.00 246.80,1836.00 246.36,1838.22 245.80,1839.00 245.02,1839.56 244.02,1839.89 242.80,1840.00 242.80,1843.20 245.02,1843.64 245.80,1844.20 246.36,1844.98 246.69,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B24" type="priority" x="250.00" y="1920.00" incLanes="B25B24_0 A24B24_0" intLanes=":B24_0_0 :B24_4_0 :B24_2_0 :B24_3_0" shape="246.80,1924.00 250.00,1924.00 250.44,1921.78 251.00,1921.00 251.78,1920.44 252.78,1920.11 254.00,1920.00 254.00,1916.80 251.78,1916.36 251.00,1915.80 250.44,1915.02 250.11,1914.02 250.00,1912.80 246.80,1912.80 246.36,1915.02 245.80,1915.80 245.02,1916.36 244.02,1916.69 242.80,1916.80 242.80,1920.00 245.02,1920.44 245.80,1921.00 246.36,1921.78 246.69,1922.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B25" type="priority" x="250.00" y="2000.00" incLanes="B26B25_0 C25B25_0" intLanes=":B25_0_0 :B25_1_0 :B25_2_0 :B25_4_0" shape="246.80,2007.20 250.00,2007.20 250.44,2004.98 251.00,2004.20 251.78,2003.64 252.78,2003.31 254.00,2003.20 254.00,2000.00 251.78,1999.56 251.00,1999.00 250.44,1998.22 250.11,1997.22 250.00,1996.00 246.80,1996.00 246.36,1998.22 245.80,1999.00 245.02,1999.56 244.02,1999.89 242.80,2000.00 242.80,2003.20 245.02,2003.64 245.80,2004.20 246.36,2004.98 246.69,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B26" type="priority" x="250.00" y="2080.00" incLanes="B27B26_0 A26B26_0" intLanes=":B26_0_0 :B26_4_0 :B26_2_0 :B26_3_0" shape="246.80,2084.00 250.00,2084.00 250.44,2081.78 251.00,2081.00 251.78,2080.44 252.78,2080.11 254.00,2080.00 254.00,2076.80 251.78,2076.36 251.00,2075.80 250.44,2075.02 250.11,2074.02 250.00,2072.80 246.80,2072.80 246.36,2075.02 245.80,2075.80 245.02,2076.36 244.02,2076.69 242.80,2076.80 242.80,2080.00 245.02,2080.44 245.80,2081.00 246.36,2081.78 246.69,2082.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B27" type="priority" x="250.00" y="2160.00" incLanes="B28B27_0 C27B27_0" intLanes=":B27_0_0 :B27_1_0 :B27_2_0 :B27_4_0" shape="246.80,2167.20 250.00,2167.20 250.44,2164.98 251.00,2164.20 251.78,2163.64 252.78,2163.31 254.00,2163.20 254.00,2160.00 251.78,2159.56 251.00,2159.00 250.44,2158.22 250.11,2157.22 250.00,2156.00 246.80,2156.00 246.36,2158.22 245.80,2159.00 245.02,2159.56 244.02,2159.89 242.80,2160.00 242.80,2163.20 245.02,2163.64 245.80,2164.20 246.36,2164.98 246.69,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B28" type="priority" x="250.00" y="2240.00" incLanes="B29B28_0 A28B28_0" intLanes=":B28_0_0 :B28_4_0 :B28_2_0 :B28_3_0" shape="246.80,2244.00 250.00,2244.00 250.44,2241.78 251.00,2241.00 251.78,2240.44 252.78,2240.11 254.00,2240.00 254.00,2236.80 251.78,2236.36 251.00,2235.80 250.44,2235.02 250.11,2234.02 250.00,2232.80 246.80,2232.80 246.36,2235.02 245.80,2235.80 245.02,2236.36 244.02,2236.69 242.80,2236.80 242.80,2240.00 245.02,2240.44 245.80,2241.00 246.36,2241.78 246.69,2242.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B29" type="priority" x="250.00" y="2320.00" incLanes="B30B29_0 C29B29_0" intLanes=":B29_0_0 :B29_1_0 :B29_2_0 :B29_4_0" shape="246.80,2327.20 250.00,2327.20 250.44,2324.98 251.00,2324.20 251.78,2323.64 252.78,2323.31 254.00,2323.20 254.00,2320.00 251.78,2319.56 251.00,2319.00 250.44,2318.22 250.11,2317.22 250.00,2316.00 246.80,2316.00 246.36,2318.22 245.80,2319.00 245.02,2319.56 244.02,2319.89 242.80,2320.00 242.80,2323.20 245.02,2323.64 245.80,2324.20 246.36,2324.98 246.69,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B3" type="priority" x="250.00" y="240.00" incLanes="B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_4_0" shape="246.80,247.20 250.00,247.20 250.44,244.98 251.00,244.20 251.78,243.64 252.78,243.31 254.00,243.20 254.00,240.00 251.78,239.56 251.00,239.00 250.44,238.22 250.11,237.22 250.00,236.00 246.80,236.00 246.36,238.22 245.80,239.00 245.02,239.56 244.02,239.89 242.80,240.00 242.80,243.20 245.02,243.64 245.80,244.20 246.36,244.98 246.69,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B30" type="priority" x="250.00" y="2400.00" incLanes="C30B30_0 A30B30_0" intLanes=":B30_3_0 :B30_1_0 :B30_2_0" shape="254.00,2403.20 254.00,2396.80 251.78,2396.36 251.00,2395.80 250.44,2395.02 250.11,2394.02 250.00,2392.80 246.80,2392.80 246.36,2395.02 245.80,2395.80 245.02,2396.36 244.02,2396.69 242.80,2396.80 242.80,2400.00 245.25,2400.24 247.00,2400.83 249.80,2402.37 251.55,2402.96">
        <request index="0" response="110" foes="110" cont="1"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="250.00" y="320.00" incLanes="B5B4_0 A4B4_0" intLanes=":B4_0_0 :B4_4_0 :B4_2_0 :B4_3_0" shape="246.80,324.00 250.00,324.00 250.44,321.78 251.00,321.00 251.78,320.44 252.78,320.11 254.00,320.00 254.00,316.80 251.78,316.36 251.00,315.80 250.44,315.02 250.11,314.02 250.00,312.80 246.80,312.80 246.36,315.02 245.80,315.80 245.02,316.36 244.02,316.69 242.80,316.80 242.80,320.00 245.02,320.44 245.80,321.00 246.36,321.78 246.69,322.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="250.00" y="400.00" incLanes="B6B5_0 C5B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_4_0" shape="246.80,407.20 250.00,407.20 250.44,404.98 251.00,404.20 251.78,403.64 252.78,403.31 254.00,403.20 254.00,400.00 251.78,399.56 251.00,399.00 250.44,398.22 250.11,397.22 250.00,396.00 246.80,396.00 246.36,398.22 245.80,399.00 245.02,399.56 244.02,399.89 242.80,400.00 242.80,403.20 245.02,403.64 245.80,404.20 246.36,404.98 246.69,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B6" type="priority" x="250.00" y="480.00" incLanes="B7B6_0 A6B6_0" intLanes=":B6_0_0 :B6_4_0 :B6_2_0 :B6_3_0" shape="246.80,484.00 250.00,484.00 250.44,481.78 251.00,481.00 251.78,480.44 252.78,480.11 254.00,480.00 254.00,476.80 251.78,476.36 251.00,475.80 250.44,475.02 250.11,474.02 250.00,472.80 246.80,472.80 246.36,475.02 245.80,475.80 245.02,476.36 244.02,476.69 242.80,476.80 242.80,480.00 245.02,480.44 245.80,481.00 246.36,481.78 246.69,482.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="250.00" y="560.00" incLanes="B8B7_0 C7B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_2_0 :B7_4_0" shape="246.80,567.20 250.00,567.20 250.44,564.98 251.00,564.20 251.78,563.64 252.78,563.31 254.00,563.20 254.00,560.00 251.78,559.56 251.00,559.00 250.44,558.22 250.11,557.22 250.00,556.00 246.80,556.00 246.36,558.22 245.80,559.00 245.02,559.56 244.02,559.89 242.80,560.00 242.80,563.20 245.02,563.64 245.80,564.20 246.36,564.98 246.69,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="B8" type="priority" x="250.00" y="640.00" incLanes="B9B8_0 A8B8_0" intLanes=":B8_0_0 :B8_4_0 :B8_2_0 :B8_3_0" shape="246.80,644.00 250.00,644.00 250.44,641.78 251.00,641.00 251.78,640.44 252.78,640.11 254.00,640.00 254.00,636.80 251.78,636.36 251.00,635.80 250.44,635.02 250.11,634.02 250.00,632.80 246.80,632.80 246.36,635.02 245.80,635.80 245.02,636.36 244.02,636.69 242.80,636.80 242.80,640.00 245.02,640.44 245.80,641.00 246.36,641.78 246.69,642.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="B9" type="priority" x="250.00" y="720.00" incLanes="B10B9_0 C9B9_0" intLanes=":B9_0_0 :B9_1_0 :B9_2_0 :B9_4_0" shape="246.80,727.20 250.00,727.20 250.44,724.98 251.00,724.20 251.78,723.64 252.78,723.31 254.00,723.20 254.00,720.00 251.78,719.56 251.00,719.00 250.44,718.22 250.11,717.22 250.00,716.00 246.80,716.00 246.36,718.22 245.80,719.00 245.02,719.56 244.02,719.89 242.80,720.00 242.80,723.20 245.02,723.64 245.80,724.20 246.36,724.98 246.69,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C0" type="priority" x="500.00" y="0.00" incLanes="D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_4_0" shape="500.00,7.20 503.20,7.20 503.64,4.98 504.20,4.20 504.98,3.64 505.98,3.31 507.20,3.20 507.20,-3.20 496.00,-3.20 496.00,3.20 498.22,3.64 499.00,4.20 499.56,4.98 499.89,5.98">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="500.00" y="80.00" incLanes="D1C1_0 C0C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_4_0" shape="500.00,87.20 503.20,87.20 503.64,84.98 504.20,84.20 504.98,83.64 505.98,83.31 507.20,83.20 507.20,80.00 504.98,79.56 504.20,79.00 503.64,78.22 503.31,77.22 503.20,76.00 500.00,76.00 499.56,78.22 499.00,79.00 498.22,79.56 497.22,79.89 496.00,80.00 496.00,83.20 498.22,83.64 499.00,84.20 499.56,84.98 499.89,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C10" type="priority" x="500.00" y="800.00" incLanes="D10C10_0 C9C10_0 B10C10_0" intLanes=":C10_0_0 :C10_1_0 :C10_2_0 :C10_3_0 :C10_4_0 :C10_5_0 :C10_7_0" shape="500.00,807.20 503.20,807.20 503.64,804.98 504.20,804.20 504.98,803.64 505.98,803.31 507.20,803.20 507.20,796.80 504.98,796.36 504.20,795.80 503.64,795.02 503.31,794.02 503.20,792.80 500.00,792.80 499.56,795.02 499.00,795.80 498.22,796.36 497.22,796.69 496.00,796.80 496.00,803.20 498.22,803.64 499.00,804.20 499.56,804.98 499.89,805.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="C11" type="priority" x="500.00" y="880.00" incLanes="D11C11_0 C10C11_0" intLanes=":C11_0_0 :C11_1_0 :C11_2_0 :C11_4_0" shape="500.00,887.20 503.20,887.20 503.64,884.98 504.20,884.20 504.98,883.64 505.98,883.31 507.20,883.20 507.20,880.00 504.98,879.56 504.20,879.00 503.64,878.22 503.31,877.22 503.20,876.00 500.00,876.00 499.56,878.22 499.00,879.00 498.22,879.56 497.22,879.89 496.00,880.00 496.00,883.20 498.22,883.64 499.00,884.20 499.56,884.98 499.89,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C12" type="priority" x="500.00" y="960.00" incLanes="C11C12_0 B12C12_0" intLanes=":C12_0_0 :C12_1_0 :C12_2_0 :C12_4_0" shape="500.00,964.00 503.20,964.00 503.64,961.78 504.20,961.00 504.98,960.44 505.98,960.11 507.20,960.00 507.20,956.80 504.98,956.36 504.20,955.80 503.64,955.02 503.31,954.02 503.20,952.80 500.00,952.80 499.56,955.02 499.00,955.80 498.22,956.36 497.22,956.69 496.00,956.80 496.00,960.00 498.22,960.44 499.00,961.00 499.56,961.78 499.89,962.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C13" type="priority" x="500.00" y="1040.00" incLanes="D13C13_0 C12C13_0" intLanes=":C13_0_0 :C13_1_0 :C13_2_0 :C13_4_0" shape="500.00,1047.20 503.20,1047.20 503.64,1044.98 504.20,1044.20 504.98,1043.64 505.98,1043.31 507.20,1043.20 507.20,1040.00 504.98,1039.56 504.20,1039.00 503.64,1038.22 503.31,1037.22 503.20,1036.00 500.00,1036.00 499.56,1038.22 499.00,1039.00 498.22,1039.56 497.22,1039.89 496.00,1040.00 496.00,1043.20 498.22,1043.64 499.00,1044.20 499.56,1044.98 499.89,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C14" type="priority" x="500.00" y="1120.00" incLanes="C13C14_0 B14C14_0" intLanes=":C14_0_0 :C14_1_0 :C14_2_0 :C14_4_0" shape="500.00,1124.00 503.20,1124.00 503.64,1121.78 504.20,1121.00 504.98,1120.44 505.98,1120.11 507.20,1120.00 507.20,1116.80 504.98,1116.36 504.20,1115.80 503.64,1115.02 503.31,1114.02 503.20,1112.80 500.00,1112.80 499.56,1115.02 499.00,1115.80 498.22,1116.36 497.22,1116.69 496.00,1116.80 496.00,1120.00 498.22,1120.44 499.00,1121.00 499.56,1121.78 499.89,1122.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C15" type="priority" x="500.00" y="1200.00" incLanes="D15C15_0 C14C15_0" intLanes=":C15_0_0 :C15_1_0 :C15_2_0 :C15_4_0" shape="500.00,1207.20 503.20,1207.20 503.64,1204.98 504.20,1204.20 504.98,1203.64 505.98,1203.31 507.20,1203.20 507.20,1200.00 504.98,1199.56 504.20,1199.00 503.64,1198.22 503.31,1197.22 503.20,1196.00 500.00,1196.00 499.56,1198.22 499.00,1199.00 498.22,1199.56 497.22,1199.89 496.00,1200.00 496.00,1203.20 498.22,1203.64 499.00,1204.20 499.56,1204.98 499.89,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C16" type="priority" x="500.00" y="1280.00" incLanes="C15C16_0 B16C16_0" intLanes=":C16_0_0 :C16_1_0 :C16_2_0 :C16_4_0" shape="500.00,1284.00 503.20,1284.00 503.64,1281.78 504.20,1281.00 504.98,1280.44 505.98,1280.11 507.20,1280.00 507.20,1276.80 504.98,1276.36 504.20,1275.80 503.64,1275.02 503.31,1274.02 503.20,1272.80 500.00,1272.80 499.56,1275.02 499.00,1275.80 498.22,1276.36 497.22,1276.69 496.00,1276.80 496.00,1280.00 498.22,1280.44 499.00,1281.00 499.56,1281.78 499.89,1282.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C17" type="priority" x="500.00" y="1360.00" incLanes="D17C17_0 C16C17_0" intLanes=":C17_0_0 :C17_1_0 :C17_2_0 :C17_4_0" shape="500.00,1367.20 503.20,1367.20 503.64,1364.98 504.20,1364.20 504.98,1363.64 505.98,1363.31 507.20,1363.20 507.20,1360.00 504.98,1359.56 504.20,1359.00 503.64,1358.22 503.31,1357.22 503.20,1356.00 500.00,1356.00 499.56,1358.22 499.00,1359.00 498.22,1359.56 497.22,1359.89 496.00,1360.00 496.00,1363.20 498.22,1363.64 499.00,1364.20 499.56,1364.98 499.89,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C18" type="priority" x="500.00" y="1440.00" incLanes="C17C18_0 B18C18_0" intLanes=":C18_0_0 :C18_1_0 :C18_2_0 :C18_4_0" shape="500.00,1444.00 503.20,1444.00 503.64,1441.78 504.20,1441.00 504.98,1440.44 505.98,1440.11 507.20,1440.00 507.20,1436.80 504.98,1436.36 504.20,1435.80 503.64,1435.02 503.31,1434.02 503.20,1432.80 500.00,1432.80 499.56,1435.02 499.00,1435.80 498.22,1436.36 497.22,1436.69 496.00,1436.80 496.00,1440.00 498.22,1440.44 499.00,1441.00 499.56,1441.78 499.89,1442.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C19" type="priority" x="500.00" y="1520.00" incLanes="D19C19_0 C18C19_0" intLanes=":C19_0_0 :C19_1_0 :C19_2_0 :C19_4_0" shape="500.00,1527.20 503.20,1527.20 503.64,1524.98 504.20,1524.20 504.98,1523.64 505.98,1523.31 507.20,1523.20 507.20,1520.00 504.98,1519.56 504.20,1519.00 503.64,1518.22 503.31,1517.22 503.20,1516.00 500.00,1516.00 499.56,1518.22 499.00,1519.00 498.22,1519.56 497.22,1519.89 496.00,1520.00 496.00,1523.20 498.22,1523.64 499.00,1524.20 499.56,1524.98 499.89,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C2" type="priority" x="500.00" y="160.00" incLanes="C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_4_0" shape="500.00,164.00 503.20,164.00 503.64,161.78 504.20,161.00 504.98,160.44 505.98,160.11 507.20,160.00 507.20,156.80 504.98,156.36 504.20,155.80 503.64,155.02 503.31,154.02 503.20,152.80 500.00,152.80 499.56,155.02 499.00,155.80 498.22,156.36 497.22,156.69 496.00,156.80 496.00,160.00 498.22,160.44 499.00,161.00 499.56,161.78 499.89,162.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C20" type="priority" x="500.00" y="1600.00" incLanes="D20C20_0 C19C20_0 B20C20_0" intLanes=":C20_0_0 :C20_1_0 :C20_2_0 :C20_3_0 :C20_4_0 :C20_5_0 :C20_7_0" shape="500.00,1607.20 503.20,1607.20 503.64,1604.98 504.20,1604.20 504.98,1603.64 505.98,1603.31 507.20,1603.20 507.20,1596.80 504.98,1596.36 504.20,1595.80 503.64,1595.02 503.31,1594.02 503.20,1592.80 500.00,1592.80 499.56,1595.02 499.00,1595.80 498.22,1596.36 497.22,1596.69 496.00,1596.80 496.00,1603.20 498.22,1603.64 499.00,1604.20 499.56,1604.98 499.89,1605.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="C21" type="priority" x="500.00" y="1680.00" incLanes="D21C21_0 C20C21_0" intLanes=":C21_0_0 :C21_1_0 :C21_2_0 :C21_4_0" shape="500.00,1687.20 503.20,1687.20 503.64,1684.98 504.20,1684.20 504.98,1683.64 505.98,1683.31 507.20,1683.20 507.20,1680.00 504.98,1679.56 504.20,1679.00 503.64,1678.22 503.31,1677.22 503.20,1676.00 500.00,1676.00 499.56,1678.22 499.00,1679.00 498.22,1679.56 497.22,1679.89 496.00,1680.00 496.00,1683.20 498.22,1683.64 499.00,1684.20 499.56,1684.98 499.89,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C22" type="priority" x="500.00" y="1760.00" incLanes="C21C22_0 B22C22_0" intLanes=":C22_0_0 :C22_1_0 :C22_2_0 :C22_4_0" shape="500.00,1764.00 503.20,1764.00 503.64,1761.78 504.20,1761.00 504.98,1760.44 505.98,1760.11 507.20,1760.00 507.20,1756.80 504.98,1756.36 504.20,1755.80 503.64,1755.02 503.31,1754.02 503.20,1752.80 500.00,1752.80 499.56,1755.02 499.00,1755.80 498.22,1756.36 497.22,1756.69 496.00,1756.80 496.00,1760.00 498.22,1760.44 499.00,1761.00 499.56,1761.78 499.89,1762.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C23" type="priority" x="500.00" y="1840.00" incLanes="D23C23_0 C22C23_0" intLanes=":C23_0_0 :C23_1_0 :C23_2_0 :C23_4_0" shape="500.00,1847.20 503.20,1847.20 503.64,1844.98 504.20,1844.20 504.98,1843.64 505.98,1843.31 507.20,1843.20 507.20,1840.00 504.98,1839.56 504.20,1839.00 503.64,1838.22 503.31,1837.22 503.20,1836.00 500.00,1836.00 499.56,1838.22 499.00,1839.00 498.22,1839.56 497.22,1839.89 496.00,1840.00 496.00,1843.20 498.22,1843.64 499.00,1844.20 499.56,1844.98 499.89,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C24" type="priority" x="500.00" y="1920.00" incLanes="C23C24_0 B24C24_0" intLanes=":C24_0_0 :C24_1_0 :C24_2_0 :C24_4_0" shape="500.00,1924.00 503.20,1924.00 503.64,1921.78 504.20,1921.00 504.98,1920.44 505.98,1920.11 507.20,1920.00 507.20,1916.80 504.98,1916.36 504.20,1915.80 503.64,1915.02 503.31,1914.02 503.20,1912.80 500.00,1912.80 499.56,1915.02 499.00,1915.80 498.22,1916.36 497.22,1916.69 496.00,1916.80 496.00,1920.00 498.22,1920.44 499.00,1921.00 499.56,1921.78 499.89,1922.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C25" type="priority" x="500.00" y="2000.00" incLanes="D25C25_0 C24C25_0" intLanes=":C25_0_0 :C25_1_0 :C25_2_0 :C25_4_0" shape="500.00,2007.20 503.20,2007.20 503.64,2004.98 504.20,2004.20 504.98,2003.64 505.98,2003.31 507.20,2003.20 507.20,2000.00 504.98,1999.56 504.20,1999.00 503.64,1998.22 503.31,1997.22 503.20,1996.00 500.00,1996.00 499.56,1998.22 499.00,1999.00 498.22,1999.56 497.22,1999.89 496.00,2000.00 496.00,2003.20 498.22,2003.64 499.00,2004.20 499.56,2004.98 499.89,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C26" type="priority" x="500.00" y="2080.00" incLanes="C25C26_0 B26C26_0" intLanes=":C26_0_0 :C26_1_0 :C26_2_0 :C26_4_0" shape="500.00,2084.00 503.20,2084.00 503.64,2081.78 504.20,2081.00 504.98,2080.44 505.98,2080.11 507.20,2080.00 507.20,2076.80 504.98,2076.36 504.20,2075.80 503.64,2075.02 503.31,2074.02 503.20,2072.80 500.00,2072.80 499.56,2075.02 499.00,2075.80 498.22,2076.36 497.22,2076.69 496.00,2076.80 496.00,2080.00 498.22,2080.44 499.00,2081.00 499.56,2081.78 499.89,2082.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C27" type="priority" x="500.00" y="2160.00" incLanes="D27C27_0 C26C27_0" intLanes=":C27_0_0 :C27_1_0 :C27_2_0 :C27_4_0" shape="500.00,2167.20 503.20,2167.20 503.64,2164.98 504.20,2164.20 504.98,2163.64 505.98,2163.31 507.20,2163.20 507.20,2160.00 504.98,2159.56 504.20,2159.00 503.64,2158.22 503.31,2157.22 503.20,2156.00 500.00,2156.00 499.56,2158.22 499.00,2159.00 498.22,2159.56 497.22,2159.89 496.00,2160.00 496.00,2163.20 498.22,2163.64 499.00,2164.20 499.56,2164.98 499.89,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C28" type="priority" x="500.00" y="2240.00" incLanes="C27C28_0 B28C28_0" intLanes=":C28_0_0 :C28_1_0 :C28_2_0 :C28_4_0" shape="500.00,2244.00 503.20,2244.00 503.64,2241.78 504.20,2241.00 504.98,2240.44 505.98,2240.11 507.20,2240.00 507.20,2236.80 504.98,2236.36 504.20,2235.80 503.64,2235.02 503.31,2234.02 503.20,2232.80 500.00,2232.80 499.56,2235.02 499.00,2235.80 498.22,2236.36 497.22,2236.69 496.00,2236.80 496.00,2240.00 498.22,2240.44 499.00,2241.00 499.56,2241.78 499.89,2242.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C29" type="priority" x="500.00" y="2320.00" incLanes="D29C29_0 C28C29_0" intLanes=":C29_0_0 :C29_1_0 :C29_2_0 :C29_4_0" shape="500.00,2327.20 503.20,2327.20 503.64,2324.98 504.20,2324.20 504.98,2323.64 505.98,2323.31 507.20,2323.20 507.20,2320.00 504.98,2319.56 504.20,2319.00 503.64,2318.22 503.31,2317.22 503.20,2316.00 500.00,2316.00 499.56,2318.22 499.00,2319.00 498.22,2319.56 497.22,2319.89 496.00,2320.00 496.00,2323.20 498.22,2323.64 499.00,2324.20 499.56,2324.98 499.89,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C3" type="priority" x="500.00" y="240.00" incLanes="D3C3_0 C2C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_2_0 :C3_4_0" shape="500.00,247.20 503.20,247.20 503.64,244.98 504.20,244.20 504.98,243.64 505.98,243.31 507.20,243.20 507.20,240.00 504.98,239.56 504.20,239.00 503.64,238.22 503.31,237.22 503.20,236.00 500.00,236.00 499.56,238.22 499.00,239.00 498.22,239.56 497.22,239.89 496.00,240.00 496.00,243.20 498.22,243.64 499.00,244.20 499.56,244.98 499.89,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C30" type="priority" x="500.00" y="2400.00" incLanes="D30C30_0 C29C30_0 B30C30_0" intLanes=":C30_0_0 :C30_1_0 :C30_2_0 :C30_3_0" shape="507.20,2403.20 507.20,2396.80 504.98,2396.36 504.20,2395.80 503.64,2395.02 503.31,2394.02 503.20,2392.80 500.00,2392.80 499.56,2395.02 499.00,2395.80 498.22,2396.36 497.22,2396.69 496.00,2396.80 496.00,2403.20">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="500.00" y="320.00" incLanes="C3C4_0 B4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_4_0" shape="500.00,324.00 503.20,324.00 503.64,321.78 504.20,321.00 504.98,320.44 505.98,320.11 507.20,320.00 507.20,316.80 504.98,316.36 504.20,315.80 503.64,315.02 503.31,314.02 503.20,312.80 500.00,312.80 499.56,315.02 499.00,315.80 498.22,316.36 497.22,316.69 496.00,316.80 496.00,320.00 498.22,320.44 499.00,321.00 499.56,321.78 499.89,322.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C5" type="priority" x="500.00" y="400.00" incLanes="D5C5_0 C4C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_4_0" shape="500.00,407.20 503.20,407.20 503.64,404.98 504.20,404.20 504.98,403.64 505.98,403.31 507.20,403.20 507.20,400.00 504.98,399.56 504.20,399.00 503.64,398.22 503.31,397.22 503.20,396.00 500.00,396.00 499.56,398.22 499.00,399.00 498.22,399.56 497.22,399.89 496.00,400.00 496.00,403.20 498.22,403.64 499.00,404.20 499.56,404.98 499.89,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C6" type="priority" x="500.00" y="480.00" incLanes="C5C6_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_4_0" shape="500.00,484.00 503.20,484.00 503.64,481.78 504.20,481.00 504.98,480.44 505.98,480.11 507.20,480.00 507.20,476.80 504.98,476.36 504.20,475.80 503.64,475.02 503.31,474.02 503.20,472.80 500.00,472.80 499.56,475.02 499.00,475.80 498.22,476.36 497.22,476.69 496.00,476.80 496.00,480.00 498.22,480.44 499.00,481.00 499.56,481.78 499.89,482.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C7" type="priority" x="500.00" y="560.00" incLanes="D7C7_0 C6C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_2_0 :C7_4_0" shape="500.00,567.20 503.20,567.20 503.64,564.98 504.20,564.20 504.98,563.64 505.98,563.31 507.20,563.20 507.20,560.00 504.98,559.56 504.20,559.00 503.64,558.22 503.31,557.22 503.20,556.00 500.00,556.00 499.56,558.22 499.00,559.00 498.22,559.56 497.22,559.89 496.00,560.00 496.00,563.20 498.22,563.64 499.00,564.20 499.56,564.98 499.89,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C8" type="priority" x="500.00" y="640.00" incLanes="C7C8_0 B8C8_0" intLanes=":C8_0_0 :C8_1_0 :C8_2_0 :C8_4_0" shape="500.00,644.00 503.20,644.00 503.64,641.78 504.20,641.00 504.98,640.44 505.98,640.11 507.20,640.00 507.20,636.80 504.98,636.36 504.20,635.80 503.64,635.02 503.31,634.02 503.20,632.80 500.00,632.80 499.56,635.02 499.00,635.80 498.22,636.36 497.22,636.69 496.00,636.80 496.00,640.00 498.22,640.44 499.00,641.00 499.56,641.78 499.89,642.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="C9" type="priority" x="500.00" y="720.00" incLanes="D9C9_0 C8C9_0" intLanes=":C9_0_0 :C9_1_0 :C9_2_0 :C9_4_0" shape="500.00,727.20 503.20,727.20 503.64,724.98 504.20,724.20 504.98,723.64 505.98,723.31 507.20,723.20 507.20,720.00 504.98,719.56 504.20,719.00 503.64,718.22 503.31,717.22 503.20,716.00 500.00,716.00 499.56,718.22 499.00,719.00 498.22,719.56 497.22,719.89 496.00,720.00 496.00,723.20 498.22,723.64 499.00,724.20 499.56,724.98 499.89,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D0" type="priority" x="750.00" y="0.00" incLanes="D1D0_0 E0D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0" shape="746.80,7.20 750.00,7.20 750.44,4.98 751.00,4.20 751.78,3.64 752.78,3.31 754.00,3.20 754.00,-3.20 742.80,-3.20 742.80,3.20 745.02,3.64 745.80,4.20 746.36,4.98 746.69,5.98">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="750.00" y="80.00" incLanes="D2D1_0 E1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_2_0 :D1_4_0" shape="746.80,87.20 750.00,87.20 750.44,84.98 751.00,84.20 751.78,83.64 752.78,83.31 754.00,83.20 754.00,80.00 751.78,79.56 751.00,79.00 750.44,78.22 750.11,77.22 750.00,76.00 746.80,76.00 746.36,78.22 745.80,79.00 745.02,79.56 744.02,79.89 742.80,80.00 742.80,83.20 745.02,83.64 745.80,84.20 746.36,84.98 746.69,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D10" type="priority" x="750.00" y="800.00" incLanes="D11D10_0 E10D10_0 C10D10_0" intLanes=":D10_0_0 :D10_1_0 :D10_2_0 :D10_3_0 :D10_7_0 :D10_5_0 :D10_6_0" shape="746.80,807.20 750.00,807.20 750.44,804.98 751.00,804.20 751.78,803.64 752.78,803.31 754.00,803.20 754.00,796.80 751.78,796.36 751.00,795.80 750.44,795.02 750.11,794.02 750.00,792.80 746.80,792.80 746.36,795.02 745.80,795.80 745.02,796.36 744.02,796.69 742.80,796.80 742.80,803.20 745.02,803.64 745.80,804.20 746.36,804.98 746.69,805.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="D11" type="priority" x="750.00" y="880.00" incLanes="D12D11_0 E11D11_0" intLanes=":D11_0_0 :D11_1_0 :D11_2_0 :D11_4_0" shape="746.80,887.20 750.00,887.20 750.44,884.98 751.00,884.20 751.78,883.64 752.78,883.31 754.00,883.20 754.00,880.00 751.78,879.56 751.00,879.00 750.44,878.22 750.11,877.22 750.00,876.00 746.80,876.00 746.36,878.22 745.80,879.00 745.02,879.56 744.02,879.89 742.80,880.00 742.80,883.20 745.02,883.64 745.80,884.20 746.36,884.98 746.69,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D12" type="priority" x="750.00" y="960.00" incLanes="D13D12_0 C12D12_0" intLanes=":D12_0_0 :D12_4_0 :D12_2_0 :D12_3_0" shape="746.80,964.00 750.00,964.00 750.44,961.78 751.00,961.00 751.78,960.44 752.78,960.11 754.00,960.00 754.00,956.80 751.78,956.36 751.00,955.80 750.44,955.02 750.11,954.02 750.00,952.80 746.80,952.80 746.36,955.02 745.80,955.80 745.02,956.36 744.02,956.69 742.80,956.80 742.80,960.00 745.02,960.44 745.80,961.00 746.36,961.78 746.69,962.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D13" type="priority" x="750.00" y="1040.00" incLanes="D14D13_0 E13D13_0" intLanes=":D13_0_0 :D13_1_0 :D13_2_0 :D13_4_0" shape="746.80,1047.20 750.00,1047.20 750.44,1044.98 751.00,1044.20 751.78,1043.64 752.78,1043.31 754.00,1043.20 754.00,1040.00 751.78,1039.56 751.00,1039.00 750.44,1038.22 750.11,1037.22 750.00,1036.00 746.80,1036.00 746.36,1038.22 745.80,1039.00 745.02,1039.56 744.02,1039.89 742.80,1040.00 742.80,1043.20 745.02,1043.64 745.80,1044.20 746.36,1044.98 746.69,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D14" type="priority" x="750.00" y="1120.00" incLanes="D15D14_0 C14D14_0" intLanes=":D14_0_0 :D14_4_0 :D14_2_0 :D14_3_0" shape="746.80,1124.00 750.00,1124.00 750.44,1121.78 751.00,1121.00 751.78,1120.44 752.78,1120.11 754.00,1120.00 754.00,1116.80 751.78,1116.36 751.00,1115.80 750.44,1115.02 750.11,1114.02 750.00,1112.80 746.80,1112.80 746.36,1115.02 745.80,1115.80 745.02,1116.36 744.02,1116.69 742.80,1116.80 742.80,1120.00 745.02,1120.44 745.80,1121.00 746.36,1121.78 746.69,1122.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D15" type="priority" x="750.00" y="1200.00" incLanes="D16D15_0 E15D15_0" intLanes=":D15_0_0 :D15_1_0 :D15_2_0 :D15_4_0" shape="746.80,1207.20 750.00,1207.20 750.44,1204.98 751.00,1204.20 751.78,1203.64 752.78,1203.31 754.00,1203.20 754.00,1200.00 751.78,1199.56 751.00,1199.00 750.44,1198.22 750.11,1197.22 750.00,1196.00 746.80,1196.00 746.36,1198.22 745.80,1199.00 745.02,1199.56 744.02,1199.89 742.80,1200.00 742.80,1203.20 745.02,1203.64 745.80,1204.20 746.36,1204.98 746.69,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D16" type="priority" x="750.00" y="1280.00" incLanes="D17D16_0 C16D16_0" intLanes=":D16_0_0 :D16_4_0 :D16_2_0 :D16_3_0" shape="746.80,1284.00 750.00,1284.00 750.44,1281.78 751.00,1281.00 751.78,1280.44 752.78,1280.11 754.00,1280.00 754.00,1276.80 751.78,1276.36 751.00,1275.80 750.44,1275.02 750.11,1274.02 750.00,1272.80 746.80,1272.80 746.36,1275.02 745.80,1275.80 745.02,1276.36 744.02,1276.69 742.80,1276.80 742.80,1280.00 745.02,1280.44 745.80,1281.00 746.36,1281.78 746.69,1282.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D17" type="priority" x="750.00" y="1360.00" incLanes="D18D17_0 E17D17_0" intLanes=":D17_0_0 :D17_1_0 :D17_2_0 :D17_4_0" shape="746.80,1367.20 750.00,1367.20 750.44,1364.98 751.00,1364.20 751.78,1363.64 752.78,1363.31 754.00,1363.20 754.00,1360.00 751.78,1359.56 751.00,1359.00 750.44,1358.22 750.11,1357.22 750.00,1356.00 746.80,1356.00 746.36,1358.22 745.80,1359.00 745.02,1359.56 744.02,1359.89 742.80,1360.00 742.80,1363.20 745.02,1363.64 745.80,1364.20 746.36,1364.98 746.69,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D18" type="priority" x="750.00" y="1440.00" incLanes="D19D18_0 C18D18_0" intLanes=":D18_0_0 :D18_4_0 :D18_2_0 :D18_3_0" shape="746.80,1444.00 750.00,1444.00 750.44,1441.78 751.00,1441.00 751.78,1440.44 752.78,1440.11 754.00,1440.00 754.00,1436.80 751.78,1436.36 751.00,1435.80 750.44,1435.02 750.11,1434.02 750.00,1432.80 746.80,1432.80 746.36,1435.02 745.80,1435.80 745.02,1436.36 744.02,1436.69 742.80,1436.80 742.80,1440.00 745.02,1440.44 745.80,1441.00 746.36,1441.78 746.69,1442.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D19" type="priority" x="750.00" y="1520.00" incLanes="D20D19_0 E19D19_0" intLanes=":D19_0_0 :D19_1_0 :D19_2_0 :D19_4_0" shape="746.80,1527.20 750.00,1527.20 750.44,1524.98 751.00,1524.20 751.78,1523.64 752.78,1523.31 754.00,1523.20 754.00,1520.00 751.78,1519.56 751.00,1519.00 750.44,1518.22 750.11,1517.22 750.00,1516.00 746.80,1516.00 746.36,1518.22 745.80,1519.00 745.02,1519.56 744.02,1519.89 742.80,1520.00 742.80,1523.20 745.02,1523.64 745.80,1524.20 746.36,1524.98 746.69,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D2" type="priority" x="750.00" y="160.00" incLanes="D3D2_0 C2D2_0" intLanes=":D2_0_0 :D2_4_0 :D2_2_0 :D2_3_0" shape="746.80,164.00 750.00,164.00 750.44,161.78 751.00,161.00 751.78,160.44 752.78,160.11 754.00,160.00 754.00,156.80 751.78,156.36 751.00,155.80 750.44,155.02 750.11,154.02 750.00,152.80 746.80,152.80 746.36,155.02 745.80,155.80 745.02,156.36 744.02,156.69 742.80,156.80 742.80,160.00 745.02,160.44 745.80,161.00 746.36,161.78 746.69,162.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D20" type="priority" x="750.00" y="1600.00" incLanes="D21D20_0 E20D20_0 C20D20_0" intLanes=":D20_0_0 :D20_1_0 :D20_2_0 :D20_3_0 :D20_7_0 :D20_5_0 :D20_6_0" shape="746.80,1607.20 750.00,1607.20 750.44,1604.98 751.00,1604.20 751.78,1603.64 752.78,1603.31 754.00,1603.20 754.00,1596.80 751.78,1596.36 751.00,1595.80 750.44,1595.02 750.11,1594.02 750.00,1592.80 746.80,1592.80 746.36,1595.02 745.80,1595.80 745.02,1596.36 744.02,1596.69 742.80,1596.80 742.80,1603.20 745.02,1603.64 745.80,1604.20 746.36,1604.98 746.69,1605.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="D21" type="priority" x="750.00" y="1680.00" incLanes="D22D21_0 E21D21_0" intLanes=":D21_0_0 :D21_1_0 :D21_2_0 :D21_4_0" shape="746.80,1687.20 750.00,1687.20 750.44,1684.98 751.00,1684.20 751.78,1683.64 752.78,1683.31 754.00,1683.20 754.00,1680.00 751.78,1679.56 751.00,1679.00 750.44,1678.22 750.11,1677.22 750.00,1676.00 746.80,1676.00 746.36,1678.22 745.80,1679.00 745.02,1679.56 744.02,1679.89 742.80,1680.00 742.80,1683.20 745.02,1683.64 745.80,1684.20 746.36,1684.98 746.69,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D22" type="priority" x="750.00" y="1760.00" incLanes="D23D22_0 C22D22_0" intLanes=":D22_0_0 :D22_4_0 :D22_2_0 :D22_3_0" shape="746.80,1764.00 750.00,1764.00 750.44,1761.78 751.00,1761.00 751.78,1760.44 752.78,1760.11 754.00,1760.00 754.00,1756.80 751.78,1756.36 751.00,1755.80 750.44,1755.02 750.11,1754.02 750.00,1752.80 746.80,1752.80 746.36,1755.02 745.80,1755.80 745.02,1756.36 744.02,1756.69 742.80,1756.80 742.80,1760.00 745.02,1760.44 745.80,1761.00 746.36,1761.78 746.69,1762.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D23" type="priority" x="750.00" y="1840.00" incLanes="D24D23_0 E23D23_0" intLanes=":D23_0_0 :D23_1_0 :D23_2_0 :D23_4_0" shape="746.80,1847.20 750.00,1847.20 750.44,1844.98 751.00,1844.20 751.78,1843.64 752.78,1843.31 754.00,1843.20 754.00,1840.00 751.78,1839.56 751.00,1839.00 750.44,1838.22 750.11,1837.22 750.00,1836.00 746.80,1836.00 746.36,1838.22 745.80,1839.00 745.02,1839.56 744.02,1839.89 742.80,1840.00 742.80,1843.20 745.02,1843.64 745.80,1844.20 746.36,1844.98 746.69,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D24" type="priority" x="750.00" y="1920.00" incLanes="D25D24_0 C24D24_0" intLanes=":D24_0_0 :D24_4_0 :D24_2_0 :D24_3_0" shape="746.80,1924.00 750.00,1924.00 750.44,1921.78 751.00,1921.00 751.78,1920.44 752.78,1920.11 754.00,1920.00 754.00,1916.80 751.78,1916.36 751.00,1915.80 750.44,1915.02 750.11,1914.02 750.00,1912.80 746.80,1912.80 746.36,1915.02 745.80,1915.80 745.02,1916.36 744.02,1916.69 742.80,1916.80 742.80,1920.00 745.02,1920.44 745.80,1921.00 746.36,1921.78 746.69,1922.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D25" type="priority" x="750.00" y="2000.00" incLanes="D26D25_0 E25D25_0" intLanes=":D25_0_0 :D25_1_0 :D25_2_0 :D25_4_0" shape="746.80,2007.20 750.00,2007.20 750.44,2004.98 751.00,2004.20 751.78,2003.64 752.78,2003.31 754.00,2003.20 754.00,2000.00 751.78,1999.56 751.00,1999.00 750.44,1998.22 750.11,1997.22 750.00,1996.00 746.80,1996.00 746.36,1998.22 745.80,1999.00 745.02,1999.56 744.02,1999.89 742.80,2000.00 742.80,2003.20 745.02,2003.64 745.80,2004.20 746.36,2004.98 746.69,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D26" type="priority" x="750.00" y="2080.00" incLanes="D27D26_0 C26D26_0" intLanes=":D26_0_0 :D26_4_0 :D26_2_0 :D26_3_0" shape="746.80,2084.00 750.00,2084.00 750.44,2081.78 751.00,2081.00 751.78,2080.44 752.78,2080.11 754.00,2080.00 754.00,2076.80 751.78,2076.36 751.00,2075.80 750.44,2075.02 750.11,2074.02 750.00,2072.80 746.80,2072.80 746.36,2075.02 745.80,2075.80 745.02,2076.36 744.02,2076.69 742.80,2076.80 742.80,2080.00 745.02,2080.44 745.80,2081.00 746.36,2081.78 746.69,2082.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D27" type="priority" x="750.00" y="2160.00" incLanes="D28D27_0 E27D27_0" intLanes=":D27_0_0 :D27_1_0 :D27_2_0 :D27_4_0" shape="746.80,2167.20 750.00,2167.20 750.44,2164.98 751.00,2164.20 751.78,2163.64 752.78,2163.31 754.00,2163.20 754.00,2160.00 751.78,2159.56 751.00,2159.00 750.44,2158.22 750.11,2157.22 750.00,2156.00 746.80,2156.00 746.36,2158.22 745.80,2159.00 745.02,2159.56 744.02,2159.89 742.80,2160.00 742.80,2163.20 745.02,2163.64 745.80,2164.20 746.36,2164.98 746.69,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D28" type="priority" x="750.00" y="2240.00" incLanes="D29D28_0 C28D28_0" intLanes=":D28_0_0 :D28_4_0 :D28_2_0 :D28_3_0" shape="746.80,2244.00 750.00,2244.00 750.44,2241.78 751.00,2241.00 751.78,2240.44 752.78,2240.11 754.00,2240.00 754.00,2236.80 751.78,2236.36 751.00,2235.80 750.44,2235.02 750.11,2234.02 750.00,2232.80 746.80,2232.80 746.36,2235.02 745.80,2235.80 745.02,2236.36 744.02,2236.69 742.80,2236.80 742.80,2240.00 745.02,2240.44 745.80,2241.00 746.36,2241.78 746.69,2242.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D29" type="priority" x="750.00" y="2320.00" incLanes="D30D29_0 E29D29_0" intLanes=":D29_0_0 :D29_1_0 :D29_2_0 :D29_4_0" shape="746.80,2327.20 750.00,2327.20 750.44,2324.98 751.00,2324.20 751.78,2323.64 752.78,2323.31 754.00,2323.20 754.00,2320.00 751.78,2319.56 751.00,2319.00 750.44,2318.22 750.11,2317.22 750.00,2316.00 746.80,2316.00 746.36,2318.22 745.80,2319.00 745.02,2319.56 744.02,2319.89 742.80,2320.00 742.80,2323.20 745.02,2323.64 745.80,2324.20 746.36,2324.98 746.69,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D3" type="priority" x="750.00" y="240.00" incLanes="D4D3_0 E3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_2_0 :D3_4_0" shape="746.80,247.20 750.00,247.20 750.44,244.98 751.00,244.20 751.78,243.64 752.78,243.31 754.00,243.20 754.00,240.00 751.78,239.56 751.00,239.00 750.44,238.22 750.11,237.22 750.00,236.00 746.80,236.00 746.36,238.22 745.80,239.00 745.02,239.56 744.02,239.89 742.80,240.00 742.80,243.20 745.02,243.64 745.80,244.20 746.36,244.98 746.69,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D30" type="priority" x="750.00" y="2400.00" incLanes="E30D30_0 C30D30_0" intLanes=":D30_0_0 :D30_4_0 :D30_2_0 :D30_3_0" shape="754.00,2403.20 754.00,2396.80 751.78,2396.36 751.00,2395.80 750.44,2395.02 750.11,2394.02 750.00,2392.80 746.80,2392.80 746.36,2395.02 745.80,2395.80 745.02,2396.36 744.02,2396.69 742.80,2396.80 742.80,2403.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="750.00" y="320.00" incLanes="D5D4_0 C4D4_0" intLanes=":D4_0_0 :D4_4_0 :D4_2_0 :D4_3_0" shape="746.80,324.00 750.00,324.00 750.44,321.78 751.00,321.00 751.78,320.44 752.78,320.11 754.00,320.00 754.00,316.80 751.78,316.36 751.00,315.80 750.44,315.02 750.11,314.02 750.00,312.80 746.80,312.80 746.36,315.02 745.80,315.80 745.02,316.36 744.02,316.69 742.80,316.80 742.80,320.00 745.02,320.44 745.80,321.00 746.36,321.78 746.69,322.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D5" type="priority" x="750.00" y="400.00" incLanes="D6D5_0 E5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_2_0 :D5_4_0" shape="746.80,407.20 750.00,407.20 750.44,404.98 751.00,404.20 751.78,403.64 752.78,403.31 754.00,403.20 754.00,400.00 751.78,399.56 751.00,399.00 750.44,398.22 750.11,397.22 750.00,396.00 746.80,396.00 746.36,398.22 745.80,399.00 745.02,399.56 744.02,399.89 742.80,400.00 742.80,403.20 745.02,403.64 745.80,404.20 746.36,404.98 746.69,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D6" type="priority" x="750.00" y="480.00" incLanes="D7D6_0 C6D6_0" intLanes=":D6_0_0 :D6_4_0 :D6_2_0 :D6_3_0" shape="746.80,484.00 750.00,484.00 750.44,481.78 751.00,481.00 751.78,480.44 752.78,480.11 754.00,480.00 754.00,476.80 751.78,476.36 751.00,475.80 750.44,475.02 750.11,474.02 750.00,472.80 746.80,472.80 746.36,475.02 745.80,475.80 745.02,476.36 744.02,476.69 742.80,476.80 742.80,480.00 745.02,480.44 745.80,481.00 746.36,481.78 746.69,482.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D7" type="priority" x="750.00" y="560.00" incLanes="D8D7_0 E7D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_2_0 :D7_4_0" shape="746.80,567.20 750.00,567.20 750.44,564.98 751.00,564.20 751.78,563.64 752.78,563.31 754.00,563.20 754.00,560.00 751.78,559.56 751.00,559.00 750.44,558.22 750.11,557.22 750.00,556.00 746.80,556.00 746.36,558.22 745.80,559.00 745.02,559.56 744.02,559.89 742.80,560.00 742.80,563.20 745.02,563.64 745.80,564.20 746.36,564.98 746.69,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="D8" type="priority" x="750.00" y="640.00" incLanes="D9D8_0 C8D8_0" intLanes=":D8_0_0 :D8_4_0 :D8_2_0 :D8_3_0" shape="746.80,644.00 750.00,644.00 750.44,641.78 751.00,641.00 751.78,640.44 752.78,640.11 754.00,640.00 754.00,636.80 751.78,636.36 751.00,635.80 750.44,635.02 750.11,634.02 750.00,632.80 746.80,632.80 746.36,635.02 745.80,635.80 745.02,636.36 744.02,636.69 742.80,636.80 742.80,640.00 745.02,640.44 745.80,641.00 746.36,641.78 746.69,642.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="D9" type="priority" x="750.00" y="720.00" incLanes="D10D9_0 E9D9_0" intLanes=":D9_0_0 :D9_1_0 :D9_2_0 :D9_4_0" shape="746.80,727.20 750.00,727.20 750.44,724.98 751.00,724.20 751.78,723.64 752.78,723.31 754.00,723.20 754.00,720.00 751.78,719.56 751.00,719.00 750.44,718.22 750.11,717.22 750.00,716.00 746.80,716.00 746.36,718.22 745.80,719.00 745.02,719.56 744.02,719.89 742.80,720.00 742.80,723.20 745.02,723.64 745.80,724.20 746.36,724.98 746.69,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E0" type="priority" x="1000.00" y="0.00" incLanes="F0E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_2_0 :E0_4_0" shape="1000.00,7.20 1003.20,7.20 1003.64,4.98 1004.20,4.20 1004.98,3.64 1005.98,3.31 1007.20,3.20 1007.20,-3.20 996.00,-3.20 996.00,3.20 998.22,3.64 999.00,4.20 999.56,4.98 999.89,5.98">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="1000.00" y="80.00" incLanes="F1E1_0 E0E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_2_0 :E1_4_0" shape="1000.00,87.20 1003.20,87.20 1003.64,84.98 1004.20,84.20 1004.98,83.64 1005.98,83.31 1007.20,83.20 1007.20,80.00 1004.98,79.56 1004.20,79.00 1003.64,78.22 1003.31,77.22 1003.20,76.00 1000.00,76.00 999.56,78.22 999.00,79.00 998.22,79.56 997.22,79.89 996.00,80.00 996.00,83.20 998.22,83.64 999.00,84.20 999.56,84.98 999.89,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E10" type="priority" x="1000.00" y="800.00" incLanes="F10E10_0 E9E10_0 D10E10_0" intLanes=":E10_0_0 :E10_1_0 :E10_2_0 :E10_3_0 :E10_4_0 :E10_5_0 :E10_7_0" shape="1000.00,807.20 1003.20,807.20 1003.64,804.98 1004.20,804.20 1004.98,803.64 1005.98,803.31 1007.20,803.20 1007.20,796.80 1004.98,796.36 1004.20,795.80 1003.64,795.02 1003.31,794.02 1003.20,792.80 1000.00,792.80 999.56,795.02 999.00,795.80 998.22,796.36 997.22,796.69 996.00,796.80 996.00,803.20 998.22,803.64 999.00,804.20 999.56,804.98 999.89,805.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="E11" type="priority" x="1000.00" y="880.00" incLanes="F11E11_0 E10E11_0" intLanes=":E11_0_0 :E11_1_0 :E11_2_0 :E11_4_0" shape="1000.00,887.20 1003.20,887.20 1003.64,884.98 1004.20,884.20 1004.98,883.64 1005.98,883.31 1007.20,883.20 1007.20,880.00 1004.98,879.56 1004.20,879.00 1003.64,878.22 1003.31,877.22 1003.20,876.00 1000.00,876.00 999.56,878.22 999.00,879.00 998.22,879.56 997.22,879.89 996.00,880.00 996.00,883.20 998.22,883.64 999.00,884.20 999.56,884.98 999.89,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E12" type="priority" x="1000.00" y="960.00" incLanes="E11E12_0 D12E12_0" intLanes=":E12_0_0 :E12_1_0 :E12_2_0 :E12_4_0" shape="1000.00,964.00 1003.20,964.00 1003.64,961.78 1004.20,961.00 1004.98,960.44 1005.98,960.11 1007.20,960.00 1007.20,956.80 1004.98,956.36 1004.20,955.80 1003.64,955.02 1003.31,954.02 1003.20,952.80 1000.00,952.80 999.56,955.02 999.00,955.80 998.22,956.36 997.22,956.69 996.00,956.80 996.00,960.00 998.22,960.44 999.00,961.00 999.56,961.78 999.89,962.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E13" type="priority" x="1000.00" y="1040.00" incLanes="F13E13_0 E12E13_0" intLanes=":E13_0_0 :E13_1_0 :E13_2_0 :E13_4_0" shape="1000.00,1047.20 1003.20,1047.20 1003.64,1044.98 1004.20,1044.20 1004.98,1043.64 1005.98,1043.31 1007.20,1043.20 1007.20,1040.00 1004.98,1039.56 1004.20,1039.00 1003.64,1038.22 1003.31,1037.22 1003.20,1036.00 1000.00,1036.00 999.56,1038.22 999.00,1039.00 998.22,1039.56 997.22,1039.89 996.00,1040.00 996.00,1043.20 998.22,1043.64 999.00,1044.20 999.56,1044.98 999.89,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E14" type="priority" x="1000.00" y="1120.00" incLanes="E13E14_0 D14E14_0" intLanes=":E14_0_0 :E14_1_0 :E14_2_0 :E14_4_0" shape="1000.00,1124.00 1003.20,1124.00 1003.64,1121.78 1004.20,1121.00 1004.98,1120.44 1005.98,1120.11 1007.20,1120.00 1007.20,1116.80 1004.98,1116.36 1004.20,1115.80 1003.64,1115.02 1003.31,1114.02 1003.20,1112.80 1000.00,1112.80 999.56,1115.02 999.00,1115.80 998.22,1116.36 997.22,1116.69 996.00,1116.80 996.00,1120.00 998.22,1120.44 999.00,1121.00 999.56,1121.78 999.89,1122.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E15" type="priority" x="1000.00" y="1200.00" incLanes="F15E15_0 E14E15_0" intLanes=":E15_0_0 :E15_1_0 :E15_2_0 :E15_4_0" shape="1000.00,1207.20 1003.20,1207.20 1003.64,1204.98 1004.20,1204.20 1004.98,1203.64 1005.98,1203.31 1007.20,1203.20 1007.20,1200.00 1004.98,1199.56 1004.20,1199.00 1003.64,1198.22 1003.31,1197.22 1003.20,1196.00 1000.00,1196.00 999.56,1198.22 999.00,1199.00 998.22,1199.56 997.22,1199.89 996.00,1200.00 996.00,1203.20 998.22,1203.64 999.00,1204.20 999.56,1204.98 999.89,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E16" type="priority" x="1000.00" y="1280.00" incLanes="E15E16_0 D16E16_0" intLanes=":E16_0_0 :E16_1_0 :E16_2_0 :E16_4_0" shape="1000.00,1284.00 1003.20,1284.00 1003.64,1281.78 1004.20,1281.00 1004.98,1280.44 1005.98,1280.11 1007.20,1280.00 1007.20,1276.80 1004.98,1276.36 1004.20,1275.80 1003.64,1275.02 1003.31,1274.02 1003.20,1272.80 1000.00,1272.80 999.56,1275.02 999.00,1275.80 998.22,1276.36 997.22,1276.69 996.00,1276.80 996.00,1280.00 998.22,1280.44 999.00,1281.00 999.56,1281.78 999.89,1282.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E17" type="priority" x="1000.00" y="1360.00" incLanes="F17E17_0 E16E17_0" intLanes=":E17_0_0 :E17_1_0 :E17_2_0 :E17_4_0" shape="1000.00,1367.20 1003.20,1367.20 1003.64,1364.98 1004.20,1364.20 1004.98,1363.64 1005.98,1363.31 1007.20,1363.20 1007.20,1360.00 1004.98,1359.56 1004.20,1359.00 1003.64,1358.22 1003.31,1357.22 1003.20,1356.00 1000.00,1356.00 999.56,1358.22 999.00,1359.00 998.22,1359.56 997.22,1359.89 996.00,1360.00 996.00,1363.20 998.22,1363.64 999.00,1364.20 999.56,1364.98 999.89,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E18" type="priority" x="1000.00" y="1440.00" incLanes="E17E18_0 D18E18_0" intLanes=":E18_0_0 :E18_1_0 :E18_2_0 :E18_4_0" shape="1000.00,1444.00 1003.20,1444.00 1003.64,1441.78 1004.20,1441.00 1004.98,1440.44 1005.98,1440.11 1007.20,1440.00 1007.20,1436.80 1004.98,1436.36 1004.20,1435.80 1003.64,1435.02 1003.31,1434.02 1003.20,1432.80 1000.00,1432.80 999.56,1435.02 999.00,1435.80 998.22,1436.36 997.22,1436.69 996.00,1436.80 996.00,1440.00 998.22,1440.44 999.00,1441.00 999.56,1441.78 999.89,1442.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E19" type="priority" x="1000.00" y="1520.00" incLanes="F19E19_0 E18E19_0" intLanes=":E19_0_0 :E19_1_0 :E19_2_0 :E19_4_0" shape="1000.00,1527.20 1003.20,1527.20 1003.64,1524.98 1004.20,1524.20 1004.98,1523.64 1005.98,1523.31 1007.20,1523.20 1007.20,1520.00 1004.98,1519.56 1004.20,1519.00 1003.64,1518.22 1003.31,1517.22 1003.20,1516.00 1000.00,1516.00 999.56,1518.22 999.00,1519.00 998.22,1519.56 997.22,1519.89 996.00,1520.00 996.00,1523.20 998.22,1523.64 999.00,1524.20 999.56,1524.98 999.89,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E2" type="priority" x="1000.00" y="160.00" incLanes="E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_2_0 :E2_4_0" shape="1000.00,164.00 1003.20,164.00 1003.64,161.78 1004.20,161.00 1004.98,160.44 1005.98,160.11 1007.20,160.00 1007.20,156.80 1004.98,156.36 1004.20,155.80 1003.64,155.02 1003.31,154.02 1003.20,152.80 1000.00,152.80 999.56,155.02 999.00,155.80 998.22,156.36 997.22,156.69 996.00,156.80 996.00,160.00 998.22,160.44 999.00,161.00 999.56,161.78 999.89,162.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E20" type="priority" x="1000.00" y="1600.00" incLanes="F20E20_0 E19E20_0 D20E20_0" intLanes=":E20_0_0 :E20_1_0 :E20_2_0 :E20_3_0 :E20_4_0 :E20_5_0 :E20_7_0" shape="1000.00,1607.20 1003.20,1607.20 1003.64,1604.98 1004.20,1604.20 1004.98,1603.64 1005.98,1603.31 1007.20,1603.20 1007.20,1596.80 1004.98,1596.36 1004.20,1595.80 1003.64,1595.02 1003.31,1594.02 1003.20,1592.80 1000.00,1592.80 999.56,1595.02 999.00,1595.80 998.22,1596.36 997.22,1596.69 996.00,1596.80 996.00,1603.20 998.22,1603.64 999.00,1604.20 999.56,1604.98 999.89,1605.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="E21" type="priority" x="1000.00" y="1680.00" incLanes="F21E21_0 E20E21_0" intLanes=":E21_0_0 :E21_1_0 :E21_2_0 :E21_4_0" shape="1000.00,1687.20 1003.20,1687.20 1003.64,1684.98 1004.20,1684.20 1004.98,1683.64 1005.98,1683.31 1007.20,1683.20 1007.20,1680.00 1004.98,1679.56 1004.20,1679.00 1003.64,1678.22 1003.31,1677.22 1003.20,1676.00 1000.00,1676.00 999.56,1678.22 999.00,1679.00 998.22,1679.56 997.22,1679.89 996.00,1680.00 996.00,1683.20 998.22,1683.64 999.00,1684.20 999.56,1684.98 999.89,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E22" type="priority" x="1000.00" y="1760.00" incLanes="E21E22_0 D22E22_0" intLanes=":E22_0_0 :E22_1_0 :E22_2_0 :E22_4_0" shape="1000.00,1764.00 1003.20,1764.00 1003.64,1761.78 1004.20,1761.00 1004.98,1760.44 1005.98,1760.11 1007.20,1760.00 1007.20,1756.80 1004.98,1756.36 1004.20,1755.80 1003.64,1755.02 1003.31,1754.02 1003.20,1752.80 1000.00,1752.80 999.56,1755.02 999.00,1755.80 998.22,1756.36 997.22,1756.69 996.00,1756.80 996.00,1760.00 998.22,1760.44 999.00,1761.00 999.56,1761.78 999.89,1762.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E23" type="priority" x="1000.00" y="1840.00" incLanes="F23E23_0 E22E23_0" intLanes=":E23_0_0 :E23_1_0 :E23_2_0 :E23_4_0" shape="1000.00,1847.20 1003.20,1847.20 1003.64,1844.98 1004.20,1844.20 1004.98,1843.64 1005.98,1843.31 1007.20,1843.20 1007.20,1840.00 1004.98,1839.56 1004.20,1839.00 1003.64,1838.22 1003.31,1837.22 1003.20,1836.00 1000.00,1836.00 999.56,1838.22 999.00,1839.00 998.22,1839.56 997.22,1839.89 996.00,1840.00 996.00,1843.20 998.22,1843.64 999.00,1844.20 999.56,1844.98 999.89,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E24" type="priority" x="1000.00" y="1920.00" incLanes="E23E24_0 D24E24_0" intLanes=":E24_0_0 :E24_1_0 :E24_2_0 :E24_4_0" shape="1000.00,1924.00 1003.20,1924.00 1003.64,1921.78 1004.20,1921.00 1004.98,1920.44 1005.98,1920.11 1007.20,1920.00 1007.20,1916.80 1004.98,1916.36 1004.20,1915.80 1003.64,1915.02 1003.31,1914.02 1003.20,1912.80 1000.00,1912.80 999.56,1915.02 999.00,1915.80 998.22,1916.36 997.22,1916.69 996.00,1916.80 996.00,1920.00 998.22,1920.44 999.00,1921.00 999.56,1921.78 999.89,1922.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E25" type="priority" x="1000.00" y="2000.00" incLanes="F25E25_0 E24E25_0" intLanes=":E25_0_0 :E25_1_0 :E25_2_0 :E25_4_0" shape="1000.00,2007.20 1003.20,2007.20 1003.64,2004.98 1004.20,2004.20 1004.98,2003.64 1005.98,2003.31 1007.20,2003.20 1007.20,2000.00 1004.98,1999.56 1004.20,1999.00 1003.64,1998.22 1003.31,1997.22 1003.20,1996.00 1000.00,1996.00 999.56,1998.22 999.00,1999.00 998.22,1999.56 997.22,1999.89 996.00,2000.00 996.00,2003.20 998.22,2003.64 999.00,2004.20 999.56,2004.98 999.89,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E26" type="priority" x="1000.00" y="2080.00" incLanes="E25E26_0 D26E26_0" intLanes=":E26_0_0 :E26_1_0 :E26_2_0 :E26_4_0" shape="1000.00,2084.00 1003.20,2084.00 1003.64,2081.78 1004.20,2081.00 1004.98,2080.44 1005.98,2080.11 1007.20,2080.00 1007.20,2076.80 1004.98,2076.36 1004.20,2075.80 1003.64,2075.02 1003.31,2074.02 1003.20,2072.80 1000.00,2072.80 999.56,2075.02 999.00,2075.80 998.22,2076.36 997.22,2076.69 996.00,2076.80 996.00,2080.00 998.22,2080.44 999.00,2081.00 999.56,2081.78 999.89,2082.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E27" type="priority" x="1000.00" y="2160.00" incLanes="F27E27_0 E26E27_0" intLanes=":E27_0_0 :E27_1_0 :E27_2_0 :E27_4_0" shape="1000.00,2167.20 1003.20,2167.20 1003.64,2164.98 1004.20,2164.20 1004.98,2163.64 1005.98,2163.31 1007.20,2163.20 1007.20,2160.00 1004.98,2159.56 1004.20,2159.00 1003.64,2158.22 1003.31,2157.22 1003.20,2156.00 1000.00,2156.00 999.56,2158.22 999.00,2159.00 998.22,2159.56 997.22,2159.89 996.00,2160.00 996.00,2163.20 998.22,2163.64 999.00,2164.20 999.56,2164.98 999.89,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E28" type="priority" x="1000.00" y="2240.00" incLanes="E27E28_0 D28E28_0" intLanes=":E28_0_0 :E28_1_0 :E28_2_0 :E28_4_0" shape="1000.00,2244.00 1003.20,2244.00 1003.64,2241.78 1004.20,2241.00 1004.98,2240.44 1005.98,2240.11 1007.20,2240.00 1007.20,2236.80 1004.98,2236.36 1004.20,2235.80 1003.64,2235.02 1003.31,2234.02 1003.20,2232.80 1000.00,2232.80 999.56,2235.02 999.00,2235.80 998.22,2236.36 997.22,2236.69 996.00,2236.80 996.00,2240.00 998.22,2240.44 999.00,2241.00 999.56,2241.78 999.89,2242.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E29" type="priority" x="1000.00" y="2320.00" incLanes="F29E29_0 E28E29_0" intLanes=":E29_0_0 :E29_1_0 :E29_2_0 :E29_4_0" shape="1000.00,2327.20 1003.20,2327.20 1003.64,2324.98 1004.20,2324.20 1004.98,2323.64 1005.98,2323.31 1007.20,2323.20 1007.20,2320.00 1004.98,2319.56 1004.20,2319.00 1003.64,2318.22 1003.31,2317.22 1003.20,2316.00 1000.00,2316.00 999.56,2318.22 999.00,2319.00 998.22,2319.56 997.22,2319.89 996.00,2320.00 996.00,2323.20 998.22,2323.64 999.00,2324.20 999.56,2324.98 999.89,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E3" type="priority" x="1000.00" y="240.00" incLanes="F3E3_0 E2E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_2_0 :E3_4_0" shape="1000.00,247.20 1003.20,247.20 1003.64,244.98 1004.20,244.20 1004.98,243.64 1005.98,243.31 1007.20,243.20 1007.20,240.00 1004.98,239.56 1004.20,239.00 1003.64,238.22 1003.31,237.22 1003.20,236.00 1000.00,236.00 999.56,238.22 999.00,239.00 998.22,239.56 997.22,239.89 996.00,240.00 996.00,243.20 998.22,243.64 999.00,244.20 999.56,244.98 999.89,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E30" type="priority" x="1000.00" y="2400.00" incLanes="F30E30_0 E29E30_0 D30E30_0" intLanes=":E30_0_0 :E30_1_0 :E30_2_0 :E30_3_0" shape="1007.20,2403.20 1007.20,2396.80 1004.98,2396.36 1004.20,2395.80 1003.64,2395.02 1003.31,2394.02 1003.20,2392.80 1000.00,2392.80 999.56,2395.02 999.00,2395.80 998.22,2396.36 997.22,2396.69 996.00,2396.80 996.00,2403.20">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="1000.00" y="320.00" incLanes="E3E4_0 D4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_2_0 :E4_4_0" shape="1000.00,324.00 1003.20,324.00 1003.64,321.78 1004.20,321.00 1004.98,320.44 1005.98,320.11 1007.20,320.00 1007.20,316.80 1004.98,316.36 1004.20,315.80 1003.64,315.02 1003.31,314.02 1003.20,312.80 1000.00,312.80 999.56,315.02 999.00,315.80 998.22,316.36 997.22,316.69 996.00,316.80 996.00,320.00 998.22,320.44 999.00,321.00 999.56,321.78 999.89,322.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E5" type="priority" x="1000.00" y="400.00" incLanes="F5E5_0 E4E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_2_0 :E5_4_0" shape="1000.00,407.20 1003.20,407.20 1003.64,404.98 1004.20,404.20 1004.98,403.64 1005.98,403.31 1007.20,403.20 1007.20,400.00 1004.98,399.56 1004.20,399.00 1003.64,398.22 1003.31,397.22 1003.20,396.00 1000.00,396.00 999.56,398.22 999.00,399.00 998.22,399.56 997.22,399.89 996.00,400.00 996.00,403.20 998.22,403.64 999.00,404.20 999.56,404.98 999.89,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E6" type="priority" x="1000.00" y="480.00" incLanes="E5E6_0 D6E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_2_0 :E6_4_0" shape="1000.00,484.00 1003.20,484.00 1003.64,481.78 1004.20,481.00 1004.98,480.44 1005.98,480.11 1007.20,480.00 1007.20,476.80 1004.98,476.36 1004.20,475.80 1003.64,475.02 1003.31,474.02 1003.20,472.80 1000.00,472.80 999.56,475.02 999.00,475.80 998.22,476.36 997.22,476.69 996.00,476.80 996.00,480.00 998.22,480.44 999.00,481.00 999.56,481.78 999.89,482.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E7" type="priority" x="1000.00" y="560.00" incLanes="F7E7_0 E6E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_2_0 :E7_4_0" shape="1000.00,567.20 1003.20,567.20 1003.64,564.98 1004.20,564.20 1004.98,563.64 1005.98,563.31 1007.20,563.20 1007.20,560.00 1004.98,559.56 1004.20,559.00 1003.64,558.22 1003.31,557.22 1003.20,556.00 1000.00,556.00 999.56,558.22 999.00,559.00 998.22,559.56 997.22,559.89 996.00,560.00 996.00,563.20 998.22,563.64 999.00,564.20 999.56,564.98 999.89,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E8" type="priority" x="1000.00" y="640.00" incLanes="E7E8_0 D8E8_0" intLanes=":E8_0_0 :E8_1_0 :E8_2_0 :E8_4_0" shape="1000.00,644.00 1003.20,644.00 1003.64,641.78 1004.20,641.00 1004.98,640.44 1005.98,640.11 1007.20,640.00 1007.20,636.80 1004.98,636.36 1004.20,635.80 1003.64,635.02 1003.31,634.02 1003.20,632.80 1000.00,632.80 999.56,635.02 999.00,635.80 998.22,636.36 997.22,636.69 996.00,636.80 996.00,640.00 998.22,640.44 999.00,641.00 999.56,641.78 999.89,642.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="E9" type="priority" x="1000.00" y="720.00" incLanes="F9E9_0 E8E9_0" intLanes=":E9_0_0 :E9_1_0 :E9_2_0 :E9_4_0" shape="1000.00,727.20 1003.20,727.20 1003.64,724.98 1004.20,724.20 1004.98,723.64 1005.98,723.31 1007.20,723.20 1007.20,720.00 1004.98,719.56 1004.20,719.00 1003.64,718.22 1003.31,717.22 1003.20,716.00 1000.00,716.00 999.56,718.22 999.00,719.00 998.22,719.56 997.22,719.89 996.00,720.00 996.00,723.20 998.22,723.64 999.00,724.20 999.56,724.98 999.89,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F0" type="priority" x="1250.00" y="0.00" incLanes="F1F0_0 G0F0_0 E0F0_0" intLanes=":F0_0_0 :F0_1_0 :F0_2_0 :F0_3_0" shape="1246.80,7.20 1250.00,7.20 1250.44,4.98 1251.00,4.20 1251.78,3.64 1252.78,3.31 1254.00,3.20 1254.00,-3.20 1242.80,-3.20 1242.80,3.20 1245.02,3.64 1245.80,4.20 1246.36,4.98 1246.69,5.98">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="F1" type="priority" x="1250.00" y="80.00" incLanes="F2F1_0 G1F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_2_0 :F1_4_0" shape="1246.80,87.20 1250.00,87.20 1250.44,84.98 1251.00,84.20 1251.78,83.64 1252.78,83.31 1254.00,83.20 1254.00,80.00 1251.78,79.56 1251.00,79.00 1250.44,78.22 1250.11,77.22 1250.00,76.00 1246.80,76.00 1246.36,78.22 1245.80,79.00 1245.02,79.56 1244.02,79.89 1242.80,80.00 1242.80,83.20 1245.02,83.64 1245.80,84.20 1246.36,84.98 1246.69,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F10" type="priority" x="1250.00" y="800.00" incLanes="F11F10_0 G10F10_0 E10F10_0" intLanes=":F10_0_0 :F10_1_0 :F10_2_0 :F10_3_0 :F10_7_0 :F10_5_0 :F10_6_0" shape="1246.80,807.20 1250.00,807.20 1250.44,804.98 1251.00,804.20 1251.78,803.64 1252.78,803.31 1254.00,803.20 1254.00,796.80 1251.78,796.36 1251.00,795.80 1250.44,795.02 1250.11,794.02 1250.00,792.80 1246.80,792.80 1246.36,795.02 1245.80,795.80 1245.02,796.36 1244.02,796.69 1242.80,796.80 1242.80,803.20 1245.02,803.64 1245.80,804.20 1246.36,804.98 1246.69,805.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="F11" type="priority" x="1250.00" y="880.00" incLanes="F12F11_0 G11F11_0" intLanes=":F11_0_0 :F11_1_0 :F11_2_0 :F11_4_0" shape="1246.80,887.20 1250.00,887.20 1250.44,884.98 1251.00,884.20 1251.78,883.64 1252.78,883.31 1254.00,883.20 1254.00,880.00 1251.78,879.56 1251.00,879.00 1250.44,878.22 1250.11,877.22 1250.00,876.00 1246.80,876.00 1246.36,878.22 1245.80,879.00 1245.02,879.56 1244.02,879.89 1242.80,880.00 1242.80,883.20 1245.02,883.64 1245.80,884.20 1246.36,884.98 1246.69,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F12" type="priority" x="1250.00" y="960.00" incLanes="F13F12_0 E12F12_0" intLanes=":F12_0_0 :F12_4_0 :F12_2_0 :F12_3_0" shape="1246.80,964.00 1250.00,964.00 1250.44,961.78 1251.00,961.00 1251.78,960.44 1252.78,960.11 1254.00,960.00 1254.00,956.80 1251.78,956.36 1251.00,955.80 1250.44,955.02 1250.11,954.02 1250.00,952.80 1246.80,952.80 1246.36,955.02 1245.80,955.80 1245.02,956.36 1244.02,956.69 1242.80,956.80 1242.80,960.00 1245.02,960.44 1245.80,961.00 1246.36,961.78 1246.69,962.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F13" type="priority" x="1250.00" y="1040.00" incLanes="F14F13_0 G13F13_0" intLanes=":F13_0_0 :F13_1_0 :F13_2_0 :F13_4_0" shape="1246.80,1047.20 1250.00,1047.20 1250.44,1044.98 1251.00,1044.20 1251.78,1043.64 1252.78,1043.31 1254.00,1043.20 1254.00,1040.00 1251.78,1039.56 1251.00,1039.00 1250.44,1038.22 1250.11,1037.22 1250.00,1036.00 1246.80,1036.00 1246.36,1038.22 1245.80,1039.00 1245.02,1039.56 1244.02,1039.89 1242.80,1040.00 1242.80,1043.20 1245.02,1043.64 1245.80,1044.20 1246.36,1044.98 1246.69,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F14" type="priority" x="1250.00" y="1120.00" incLanes="F15F14_0 E14F14_0" intLanes=":F14_0_0 :F14_4_0 :F14_2_0 :F14_3_0" shape="1246.80,1124.00 1250.00,1124.00 1250.44,1121.78 1251.00,1121.00 1251.78,1120.44 1252.78,1120.11 1254.00,1120.00 1254.00,1116.80 1251.78,1116.36 1251.00,1115.80 1250.44,1115.02 1250.11,1114.02 1250.00,1112.80 1246.80,1112.80 1246.36,1115.02 1245.80,1115.80 1245.02,1116.36 1244.02,1116.69 1242.80,1116.80 1242.80,1120.00 1245.02,1120.44 1245.80,1121.00 1246.36,1121.78 1246.69,1122.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F15" type="priority" x="1250.00" y="1200.00" incLanes="F16F15_0 G15F15_0" intLanes=":F15_0_0 :F15_1_0 :F15_2_0 :F15_4_0" shape="1246.80,1207.20 1250.00,1207.20 1250.44,1204.98 1251.00,1204.20 1251.78,1203.64 1252.78,1203.31 1254.00,1203.20 1254.00,1200.00 1251.78,1199.56 1251.00,1199.00 1250.44,1198.22 1250.11,1197.22 1250.00,1196.00 1246.80,1196.00 1246.36,1198.22 1245.80,1199.00 1245.02,1199.56 1244.02,1199.89 1242.80,1200.00 1242.80,1203.20 1245.02,1203.64 1245.80,1204.20 1246.36,1204.98 1246.69,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F16" type="priority" x="1250.00" y="1280.00" incLanes="F17F16_0 E16F16_0" intLanes=":F16_0_0 :F16_4_0 :F16_2_0 :F16_3_0" shape="1246.80,1284.00 1250.00,1284.00 1250.44,1281.78 1251.00,1281.00 1251.78,1280.44 1252.78,1280.11 1254.00,1280.00 1254.00,1276.80 1251.78,1276.36 1251.00,1275.80 1250.44,1275.02 1250.11,1274.02 1250.00,1272.80 1246.80,1272.80 1246.36,1275.02 1245.80,1275.80 1245.02,1276.36 1244.02,1276.69 1242.80,1276.80 1242.80,1280.00 1245.02,1280.44 1245.80,1281.00 1246.36,1281.78 1246.69,1282.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F17" type="priority" x="1250.00" y="1360.00" incLanes="F18F17_0 G17F17_0" intLanes=":F17_0_0 :F17_1_0 :F17_2_0 :F17_4_0" shape="1246.80,1367.20 1250.00,1367.20 1250.44,1364.98 1251.00,1364.20 1251.78,1363.64 1252.78,1363.31 1254.00,1363.20 1254.00,1360.00 1251.78,1359.56 1251.00,1359.00 1250.44,1358.22 1250.11,1357.22 1250.00,1356.00 1246.80,1356.00 1246.36,1358.22 1245.80,1359.00 1245.02,1359.56 1244.02,1359.89 1242.80,1360.00 1242.80,1363.20 1245.02,1363.64 1245.80,1364.20 1246.36,1364.98 1246.69,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F18" type="priority" x="1250.00" y="1440.00" incLanes="F19F18_0 E18F18_0" intLanes=":F18_0_0 :F18_4_0 :F18_2_0 :F18_3_0" shape="1246.80,1444.00 1250.00,1444.00 1250.44,1441.78 1251.00,1441.00 1251.78,1440.44 1252.78,1440.11 1254.00,1440.00 1254.00,1436.80 1251.78,1436.36 1251.00,1435.80 1250.44,1435.02 1250.11,1434.02 1250.00,1432.80 1246.80,1432.80 1246.36,1435.02 1245.80,1435.80 1245.02,1436.36 1244.02,1436.69 1242.80,1436.80 1242.80,1440.00 1245.02,1440.44 1245.80,1441.00 1246.36,1441.78 1246.69,1442.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F19" type="priority" x="1250.00" y="1520.00" incLanes="F20F19_0 G19F19_0" intLanes=":F19_0_0 :F19_1_0 :F19_2_0 :F19_4_0" shape="1246.80,1527.20 1250.00,1527.20 1250.44,1524.98 1251.00,1524.20 1251.78,1523.64 1252.78,1523.31 1254.00,1523.20 1254.00,1520.00 1251.78,1519.56 1251.00,1519.00 1250.44,1518.22 1250.11,1517.22 1250.00,1516.00 1246.80,1516.00 1246.36,1518.22 1245.80,1519.00 1245.02,1519.56 1244.02,1519.89 1242.80,1520.00 1242.80,1523.20 1245.02,1523.64 1245.80,1524.20 1246.36,1524.98 1246.69,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F2" type="priority" x="1250.00" y="160.00" incLanes="F3F2_0 E2F2_0" intLanes=":F2_0_0 :F2_4_0 :F2_2_0 :F2_3_0" shape="1246.80,164.00 1250.00,164.00 1250.44,161.78 1251.00,161.00 1251.78,160.44 1252.78,160.11 1254.00,160.00 1254.00,156.80 1251.78,156.36 1251.00,155.80 1250.44,155.02 1250.11,154.02 1250.00,152.80 1246.80,152.80 1246.36,155.02 1245.80,155.80 1245.02,156.36 1244.02,156.69 1242.80,156.80 1242.80,160.00 1245.02,160.44 1245.80,161.00 1246.36,161.78 1246.69,162.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F20" type="priority" x="1250.00" y="1600.00" incLanes="F21F20_0 G20F20_0 E20F20_0" intLanes=":F20_0_0 :F20_1_0 :F20_2_0 :F20_3_0 :F20_7_0 :F20_5_0 :F20_6_0" shape="1246.80,1607.20 1250.00,1607.20 1250.44,1604.98 1251.00,1604.20 1251.78,1603.64 1252.78,1603.31 1254.00,1603.20 1254.00,1596.80 1251.78,1596.36 1251.00,1595.80 1250.44,1595.02 1250.11,1594.02 1250.00,1592.80 1246.80,1592.80 1246.36,1595.02 1245.80,1595.80 1245.02,1596.36 1244.02,1596.69 1242.80,1596.80 1242.80,1603.20 1245.02,1603.64 1245.80,1604.20 1246.36,1604.98 1246.69,1605.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="F21" type="priority" x="1250.00" y="1680.00" incLanes="F22F21_0 G21F21_0" intLanes=":F21_0_0 :F21_1_0 :F21_2_0 :F21_4_0" shape="1246.80,1687.20 1250.00,1687.20 1250.44,1684.98 1251.00,1684.20 1251.78,1683.64 1252.78,1683.31 1254.00,1683.20 1254.00,1680.00 1251.78,1679.56 1251.00,1679.00 1250.44,1678.22 1250.11,1677.22 1250.00,1676.00 1246.80,1676.00 1246.36,1678.22 1245.80,1679.00 1245.02,1679.56 1244.02,1679.89 1242.80,1680.00 1242.80,1683.20 1245.02,1683.64 1245.80,1684.20 1246.36,1684.98 1246.69,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F22" type="priority" x="1250.00" y="1760.00" incLanes="F23F22_0 E22F22_0" intLanes=":F22_0_0 :F22_4_0 :F22_2_0 :F22_3_0" shape="1246.80,1764.00 1250.00,1764.00 1250.44,1761.78 1251.00,1761.00 1251.78,1760.44 1252.78,1760.11 1254.00,1760.00 1254.00,1756.80 1251.78,1756.36 1251.00,1755.80 1250.44,1755.02 1250.11,1754.02 1250.00,1752.80 1246.80,1752.80 1246.36,1755.02 1245.80,1755.80 1245.02,1756.36 1244.02,1756.69 1242.80,1756.80 1242.80,1760.00 1245.02,1760.44 1245.80,1761.00 1246.36,1761.78 1246.69,1762.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F23" type="priority" x="1250.00" y="1840.00" incLanes="F24F23_0 G23F23_0" intLanes=":F23_0_0 :F23_1_0 :F23_2_0 :F23_4_0" shape="1246.80,1847.20 1250.00,1847.20 1250.44,1844.98 1251.00,1844.20 1251.78,1843.64 1252.78,1843.31 1254.00,1843.20 1254.00,1840.00 1251.78,1839.56 1251.00,1839.00 1250.44,1838.22 1250.11,1837.22 1250.00,1836.00 1246.80,1836.00 1246.36,1838.22 1245.80,1839.00 1245.02,1839.56 1244.02,1839.89 1242.80,1840.00 1242.80,1843.20 1245.02,1843.64 1245.80,1844.20 1246.36,1844.98 1246.69,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F24" type="priority" x="1250.00" y="1920.00" incLanes="F25F24_0 E24F24_0" intLanes=":F24_0_0 :F24_4_0 :F24_2_0 :F24_3_0" shape="1246.80,1924.00 1250.00,1924.00 1250.44,1921.78 1251.00,1921.00 1251.78,1920.44 1252.78,1920.11 1254.00,1920.00 1254.00,1916.80 1251.78,1916.36 1251.00,1915.80 1250.44,1915.02 1250.11,1914.02 1250.00,1912.80 1246.80,1912.80 1246.36,1915.02 1245.80,1915.80 1245.02,1916.36 1244.02,1916.69 1242.80,1916.80 1242.80,1920.00 1245.02,1920.44 1245.80,1921.00 1246.36,1921.78 1246.69,1922.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F25" type="priority" x="1250.00" y="2000.00" incLanes="F26F25_0 G25F25_0" intLanes=":F25_0_0 :F25_1_0 :F25_2_0 :F25_4_0" shape="1246.80,2007.20 1250.00,2007.20 1250.44,2004.98 1251.00,2004.20 1251.78,2003.64 1252.78,2003.31 1254.00,2003.20 1254.00,2000.00 1251.78,1999.56 1251.00,1999.00 1250.44,1998.22 1250.11,1997.22 1250.00,1996.00 1246.80,1996.00 1246.36,1998.22 1245.80,1999.00 1245.02,1999.56 1244.02,1999.89 1242.80,2000.00 1242.80,2003.20 1245.02,2003.64 1245.80,2004.20 1246.36,2004.98 1246.69,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F26" type="priority" x="1250.00" y="2080.00" incLanes="F27F26_0 E26F26_0" intLanes=":F26_0_0 :F26_4_0 :F26_2_0 :F26_3_0" shape="1246.80,2084.00 1250.00,2084.00 1250.44,2081.78 1251.00,2081.00 1251.78,2080.44 1252.78,2080.11 1254.00,2080.00 1254.00,2076.80 1251.78,2076.36 1251.00,2075.80 1250.44,2075.02 1250.11,2074.02 1250.00,2072.80 1246.80,2072.80 1246.36,2075.02 1245.80,2075.80 1245.02,2076.36 1244.02,2076.69 1242.80,2076.80 1242.80,2080.00 1245.02,2080.44 1245.80,2081.00 1246.36,2081.78 1246.69,2082.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F27" type="priority" x="1250.00" y="2160.00" incLanes="F28F27_0 G27F27_0" intLanes=":F27_0_0 :F27_1_0 :F27_2_0 :F27_4_0" shape="1246.80,2167.20 1250.00,2167.20 1250.44,2164.98 1251.00,2164.20 1251.78,2163.64 1252.78,2163.31 1254.00,2163.20 1254.00,2160.00 1251.78,2159.56 1251.00,2159.00 1250.44,2158.22 1250.11,2157.22 1250.00,2156.00 1246.80,2156.00 1246.36,2158.22 1245.80,2159.00 1245.02,2159.56 1244.02,2159.89 1242.80,2160.00 1242.80,2163.20 1245.02,2163.64 1245.80,2164.20 1246.36,2164.98 1246.69,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F28" type="priority" x="1250.00" y="2240.00" incLanes="F29F28_0 E28F28_0" intLanes=":F28_0_0 :F28_4_0 :F28_2_0 :F28_3_0" shape="1246.80,2244.00 1250.00,2244.00 1250.44,2241.78 1251.00,2241.00 1251.78,2240.44 1252.78,2240.11 1254.00,2240.00 1254.00,2236.80 1251.78,2236.36 1251.00,2235.80 1250.44,2235.02 1250.11,2234.02 1250.00,2232.80 1246.80,2232.80 1246.36,2235.02 1245.80,2235.80 1245.02,2236.36 1244.02,2236.69 1242.80,2236.80 1242.80,2240.00 1245.02,2240.44 1245.80,2241.00 1246.36,2241.78 1246.69,2242.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F29" type="priority" x="1250.00" y="2320.00" incLanes="F30F29_0 G29F29_0" intLanes=":F29_0_0 :F29_1_0 :F29_2_0 :F29_4_0" shape="1246.80,2327.20 1250.00,2327.20 1250.44,2324.98 1251.00,2324.20 1251.78,2323.64 1252.78,2323.31 1254.00,2323.20 1254.00,2320.00 1251.78,2319.56 1251.00,2319.00 1250.44,2318.22 1250.11,2317.22 1250.00,2316.00 1246.80,2316.00 1246.36,2318.22 1245.80,2319.00 1245.02,2319.56 1244.02,2319.89 1242.80,2320.00 1242.80,2323.20 1245.02,2323.64 1245.80,2324.20 1246.36,2324.98 1246.69,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F3" type="priority" x="1250.00" y="240.00" incLanes="F4F3_0 G3F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_2_0 :F3_4_0" shape="1246.80,247.20 1250.00,247.20 1250.44,244.98 1251.00,244.20 1251.78,243.64 1252.78,243.31 1254.00,243.20 1254.00,240.00 1251.78,239.56 1251.00,239.00 1250.44,238.22 1250.11,237.22 1250.00,236.00 1246.80,236.00 1246.36,238.22 1245.80,239.00 1245.02,239.56 1244.02,239.89 1242.80,240.00 1242.80,243.20 1245.02,243.64 1245.80,244.20 1246.36,244.98 1246.69,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F30" type="priority" x="1250.00" y="2400.00" incLanes="G30F30_0 E30F30_0" intLanes=":F30_0_0 :F30_4_0 :F30_2_0 :F30_3_0" shape="1254.00,2403.20 1254.00,2396.80 1251.78,2396.36 1251.00,2395.80 1250.44,2395.02 1250.11,2394.02 1250.00,2392.80 1246.80,2392.80 1246.36,2395.02 1245.80,2395.80 1245.02,2396.36 1244.02,2396.69 1242.80,2396.80 1242.80,2403.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="F4" type="priority" x="1250.00" y="320.00" incLanes="F5F4_0 E4F4_0" intLanes=":F4_0_0 :F4_4_0 :F4_2_0 :F4_3_0" shape="1246.80,324.00 1250.00,324.00 1250.44,321.78 1251.00,321.00 1251.78,320.44 1252.78,320.11 1254.00,320.00 1254.00,316.80 1251.78,316.36 1251.00,315.80 1250.44,315.02 1250.11,314.02 1250.00,312.80 1246.80,312.80 1246.36,315.02 1245.80,315.80 1245.02,316.36 1244.02,316.69 1242.80,316.80 1242.80,320.00 1245.02,320.44 1245.80,321.00 1246.36,321.78 1246.69,322.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="1250.00" y="400.00" incLanes="F6F5_0 G5F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_2_0 :F5_4_0" shape="1246.80,407.20 1250.00,407.20 1250.44,404.98 1251.00,404.20 1251.78,403.64 1252.78,403.31 1254.00,403.20 1254.00,400.00 1251.78,399.56 1251.00,399.00 1250.44,398.22 1250.11,397.22 1250.00,396.00 1246.80,396.00 1246.36,398.22 1245.80,399.00 1245.02,399.56 1244.02,399.89 1242.80,400.00 1242.80,403.20 1245.02,403.64 1245.80,404.20 1246.36,404.98 1246.69,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F6" type="priority" x="1250.00" y="480.00" incLanes="F7F6_0 E6F6_0" intLanes=":F6_0_0 :F6_4_0 :F6_2_0 :F6_3_0" shape="1246.80,484.00 1250.00,484.00 1250.44,481.78 1251.00,481.00 1251.78,480.44 1252.78,480.11 1254.00,480.00 1254.00,476.80 1251.78,476.36 1251.00,475.80 1250.44,475.02 1250.11,474.02 1250.00,472.80 1246.80,472.80 1246.36,475.02 1245.80,475.80 1245.02,476.36 1244.02,476.69 1242.80,476.80 1242.80,480.00 1245.02,480.44 1245.80,481.00 1246.36,481.78 1246.69,482.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F7" type="priority" x="1250.00" y="560.00" incLanes="F8F7_0 G7F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_2_0 :F7_4_0" shape="1246.80,567.20 1250.00,567.20 1250.44,564.98 1251.00,564.20 1251.78,563.64 1252.78,563.31 1254.00,563.20 1254.00,560.00 1251.78,559.56 1251.00,559.00 1250.44,558.22 1250.11,557.22 1250.00,556.00 1246.80,556.00 1246.36,558.22 1245.80,559.00 1245.02,559.56 1244.02,559.89 1242.80,560.00 1242.80,563.20 1245.02,563.64 1245.80,564.20 1246.36,564.98 1246.69,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="F8" type="priority" x="1250.00" y="640.00" incLanes="F9F8_0 E8F8_0" intLanes=":F8_0_0 :F8_4_0 :F8_2_0 :F8_3_0" shape="1246.80,644.00 1250.00,644.00 1250.44,641.78 1251.00,641.00 1251.78,640.44 1252.78,640.11 1254.00,640.00 1254.00,636.80 1251.78,636.36 1251.00,635.80 1250.44,635.02 1250.11,634.02 1250.00,632.80 1246.80,632.80 1246.36,635.02 1245.80,635.80 1245.02,636.36 1244.02,636.69 1242.80,636.80 1242.80,640.00 1245.02,640.44 1245.80,641.00 1246.36,641.78 1246.69,642.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F9" type="priority" x="1250.00" y="720.00" incLanes="F10F9_0 G9F9_0" intLanes=":F9_0_0 :F9_1_0 :F9_2_0 :F9_4_0" shape="1246.80,727.20 1250.00,727.20 1250.44,724.98 1251.00,724.20 1251.78,723.64 1252.78,723.31 1254.00,723.20 1254.00,720.00 1251.78,719.56 1251.00,719.00 1250.44,718.22 1250.11,717.22 1250.00,716.00 1246.80,716.00 1246.36,718.22 1245.80,719.00 1245.02,719.56 1244.02,719.89 1242.80,720.00 1242.80,723.20 1245.02,723.64 1245.80,724.20 1246.36,724.98 1246.69,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G0" type="priority" x="1500.00" y="0.00" incLanes="H0G0_0 F0G0_0" intLanes=":G0_0_0 :G0_1_0 :G0_2_0 :G0_4_0" shape="1500.00,7.20 1503.20,7.20 1503.64,4.98 1504.20,4.20 1504.98,3.64 1505.98,3.31 1507.20,3.20 1507.20,-3.20 1496.00,-3.20 1496.00,3.20 1498.22,3.64 1499.00,4.20 1499.56,4.98 1499.89,5.98">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="1"/>
    </junction>
    <junction id="G1" type="priority" x="1500.00" y="80.00" incLanes="H1G1_0 G0G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_2_0 :G1_4_0" shape="1500.00,87.20 1503.20,87.20 1503.64,84.98 1504.20,84.20 1504.98,83.64 1505.98,83.31 1507.20,83.20 1507.20,80.00 1504.98,79.56 1504.20,79.00 1503.64,78.22 1503.31,77.22 1503.20,76.00 1500.00,76.00 1499.56,78.22 1499.00,79.00 1498.22,79.56 1497.22,79.89 1496.00,80.00 1496.00,83.20 1498.22,83.64 1499.00,84.20 1499.56,84.98 1499.89,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G10" type="priority" x="1500.00" y="800.00" incLanes="H10G10_0 G9G10_0 F10G10_0" intLanes=":G10_0_0 :G10_1_0 :G10_2_0 :G10_3_0 :G10_4_0 :G10_5_0 :G10_7_0" shape="1500.00,807.20 1503.20,807.20 1503.64,804.98 1504.20,804.20 1504.98,803.64 1505.98,803.31 1507.20,803.20 1507.20,796.80 1504.98,796.36 1504.20,795.80 1503.64,795.02 1503.31,794.02 1503.20,792.80 1500.00,792.80 1499.56,795.02 1499.00,795.80 1498.22,796.36 1497.22,796.69 1496.00,796.80 1496.00,803.20 1498.22,803.64 1499.00,804.20 1499.56,804.98 1499.89,805.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="G11" type="priority" x="1500.00" y="880.00" incLanes="H11G11_0 G10G11_0" intLanes=":G11_0_0 :G11_1_0 :G11_2_0 :G11_4_0" shape="1500.00,887.20 1503.20,887.20 1503.64,884.98 1504.20,884.20 1504.98,883.64 1505.98,883.31 1507.20,883.20 1507.20,880.00 1504.98,879.56 1504.20,879.00 1503.64,878.22 1503.31,877.22 1503.20,876.00 1500.00,876.00 1499.56,878.22 1499.00,879.00 1498.22,879.56 1497.22,879.89 1496.00,880.00 1496.00,883.20 1498.22,883.64 1499.00,884.20 1499.56,884.98 1499.89,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G12" type="priority" x="1500.00" y="960.00" incLanes="G11G12_0 F12G12_0" intLanes=":G12_0_0 :G12_1_0 :G12_2_0 :G12_4_0" shape="1500.00,964.00 1503.20,964.00 1503.64,961.78 1504.20,961.00 1504.98,960.44 1505.98,960.11 1507.20,960.00 1507.20,956.80 1504.98,956.36 1504.20,955.80 1503.64,955.02 1503.31,954.02 1503.20,952.80 1500.00,952.80 1499.56,955.02 1499.00,955.80 1498.22,956.36 1497.22,956.69 1496.00,956.80 1496.00,960.00 1498.22,960.44 1499.00,961.00 1499.56,961.78 1499.89,962.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G13" type="priority" x="1500.00" y="1040.00" incLanes="H13G13_0 G12G13_0" intLanes=":G13_0_0 :G13_1_0 :G13_2_0 :G13_4_0" shape="1500.00,1047.20 1503.20,1047.20 1503.64,1044.98 1504.20,1044.20 1504.98,1043.64 1505.98,1043.31 1507.20,1043.20 1507.20,1040.00 1504.98,1039.56 1504.20,1039.00 1503.64,1038.22 1503.31,1037.22 1503.20,1036.00 1500.00,1036.00 1499.56,1038.22 1499.00,1039.00 1498.22,1039.56 1497.22,1039.89 1496.00,1040.00 1496.00,1043.20 1498.22,1043.64 1499.00,1044.20 1499.56,1044.98 1499.89,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G14" type="priority" x="1500.00" y="1120.00" incLanes="G13G14_0 F14G14_0" intLanes=":G14_0_0 :G14_1_0 :G14_2_0 :G14_4_0" shape="1500.00,1124.00 1503.20,1124.00 1503.64,1121.78 1504.20,1121.00 1504.98,1120.44 1505.98,1120.11 1507.20,1120.00 1507.20,1116.80 1504.98,1116.36 1504.20,1115.80 1503.64,1115.02 1503.31,1114.02 1503.20,1112.80 1500.00,1112.80 1499.56,1115.02 1499.00,1115.80 1498.22,1116.36 1497.22,1116.69 1496.00,1116.80 1496.00,1120.00 1498.22,1120.44 1499.00,1121.00 1499.56,1121.78 1499.89,1122.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G15" type="priority" x="1500.00" y="1200.00" incLanes="H15G15_0 G14G15_0" intLanes=":G15_0_0 :G15_1_0 :G15_2_0 :G15_4_0" shape="1500.00,1207.20 1503.20,1207.20 1503.64,1204.98 1504.20,1204.20 1504.98,1203.64 1505.98,1203.31 1507.20,1203.20 1507.20,1200.00 1504.98,1199.56 1504.20,1199.00 1503.64,1198.22 1503.31,1197.22 1503.20,1196.00 1500.00,1196.00 1499.56,1198.22 1499.00,1199.00 1498.22,1199.56 1497.22,1199.89 1496.00,1200.00 1496.00,1203.20 1498.22,1203.64 1499.00,1204.20 1499.56,1204.98 1499.89,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G16" type="priority" x="1500.00" y="1280.00" incLanes="G15G16_0 F16G16_0" intLanes=":G16_0_0 :G16_1_0 :G16_2_0 :G16_4_0" shape="1500.00,1284.00 1503.20,1284.00 1503.64,1281.78 1504.20,1281.00 1504.98,1280.44 1505.98,1280.11 1507.20,1280.00 1507.20,1276.80 1504.98,1276.36 1504.20,1275.80 1503.64,1275.02 1503.31,1274.02 1503.20,1272.80 1500.00,1272.80 1499.56,1275.02 1499.00,1275.80 1498.22,1276.36 1497.22,1276.69 1496.00,1276.80 1496.00,1280.00 1498.22,1280.44 1499.00,1281.00 1499.56,1281.78 1499.89,1282.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G17" type="priority" x="1500.00" y="1360.00" incLanes="H17G17_0 G16G17_0" intLanes=":G17_0_0 :G17_1_0 :G17_2_0 :G17_4_0" shape="1500.00,1367.20 1503.20,1367.20 1503.64,1364.98 1504.20,1364.20 1504.98,1363.64 1505.98,1363.31 1507.20,1363.20 1507.20,1360.00 1504.98,1359.56 1504.20,1359.00 1503.64,1358.22 1503.31,1357.22 1503.20,1356.00 1500.00,1356.00 1499.56,1358.22 1499.00,1359.00 1498.22,1359.56 1497.22,1359.89 1496.00,1360.00 1496.00,1363.20 1498.22,1363.64 1499.00,1364.20 1499.56,1364.98 1499.89,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G18" type="priority" x="1500.00" y="1440.00" incLanes="G17G18_0 F18G18_0" intLanes=":G18_0_0 :G18_1_0 :G18_2_0 :G18_4_0" shape="1500.00,1444.00 1503.20,1444.00 1503.64,1441.78 1504.20,1441.00 1504.98,1440.44 1505.98,1440.11 1507.20,1440.00 1507.20,1436.80 1504.98,1436.36 1504.20,1435.80 1503.64,1435.02 1503.31,1434.02 1503.20,1432.80 1500.00,1432.80 1499.56,1435.02 1499.00,1435.80 1498.22,1436.36 1497.22,1436.69 1496.00,1436.80 1496.00,1440.00 1498.22,1440.44 1499.00,1441.00 1499.56,1441.78 1499.89,1442.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G19" type="priority" x="1500.00" y="1520.00" incLanes="H19G19_0 G18G19_0" intLanes=":G19_0_0 :G19_1_0 :G19_2_0 :G19_4_0" shape="1500.00,1527.20 1503.20,1527.20 1503.64,1524.98 1504.20,1524.20 1504.98,1523.64 1505.98,1523.31 1507.20,1523.20 1507.20,1520.00 1504.98,1519.56 1504.20,1519.00 1503.64,1518.22 1503.31,1517.22 1503.20,1516.00 1500.00,1516.00 1499.56,1518.22 1499.00,1519.00 1498.22,1519.56 1497.22,1519.89 1496.00,1520.00 1496.00,1523.20 1498.22,1523.64 1499.00,1524.20 1499.56,1524.98 1499.89,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G2" type="priority" x="1500.00" y="160.00" incLanes="G1G2_0 F2G2_0" intLanes=":G2_0_0 :G2_1_0 :G2_2_0 :G2_4_0" shape="1500.00,164.00 1503.20,164.00 1503.64,161.78 1504.20,161.00 1504.98,160.44 1505.98,160.11 1507.20,160.00 1507.20,156.80 1504.98,156.36 1504.20,155.80 1503.64,155.02 1503.31,154.02 1503.20,152.80 1500.00,152.80 1499.56,155.02 1499.00,155.80 1498.22,156.36 1497.22,156.69 1496.00,156.80 1496.00,160.00 1498.22,160.44 1499.00,161.00 1499.56,161.78 1499.89,162.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G20" type="priority" x="1500.00" y="1600.00" incLanes="H20G20_0 G19G20_0 F20G20_0" intLanes=":G20_0_0 :G20_1_0 :G20_2_0 :G20_3_0 :G20_4_0 :G20_5_0 :G20_7_0" shape="1500.00,1607.20 1503.20,1607.20 1503.64,1604.98 1504.20,1604.20 1504.98,1603.64 1505.98,1603.31 1507.20,1603.20 1507.20,1596.80 1504.98,1596.36 1504.20,1595.80 1503.64,1595.02 1503.31,1594.02 1503.20,1592.80 1500.00,1592.80 1499.56,1595.02 1499.00,1595.80 1498.22,1596.36 1497.22,1596.69 1496.00,1596.80 1496.00,1603.20 1498.22,1603.64 1499.00,1604.20 1499.56,1604.98 1499.89,1605.98">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="G21" type="priority" x="1500.00" y="1680.00" incLanes="H21G21_0 G20G21_0" intLanes=":G21_0_0 :G21_1_0 :G21_2_0 :G21_4_0" shape="1500.00,1687.20 1503.20,1687.20 1503.64,1684.98 1504.20,1684.20 1504.98,1683.64 1505.98,1683.31 1507.20,1683.20 1507.20,1680.00 1504.98,1679.56 1504.20,1679.00 1503.64,1678.22 1503.31,1677.22 1503.20,1676.00 1500.00,1676.00 1499.56,1678.22 1499.00,1679.00 1498.22,1679.56 1497.22,1679.89 1496.00,1680.00 1496.00,1683.20 1498.22,1683.64 1499.00,1684.20 1499.56,1684.98 1499.89,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G22" type="priority" x="1500.00" y="1760.00" incLanes="G21G22_0 F22G22_0" intLanes=":G22_0_0 :G22_1_0 :G22_2_0 :G22_4_0" shape="1500.00,1764.00 1503.20,1764.00 1503.64,1761.78 1504.20,1761.00 1504.98,1760.44 1505.98,1760.11 1507.20,1760.00 1507.20,1756.80 1504.98,1756.36 1504.20,1755.80 1503.64,1755.02 1503.31,1754.02 1503.20,1752.80 1500.00,1752.80 1499.56,1755.02 1499.00,1755.80 1498.22,1756.36 1497.22,1756.69 1496.00,1756.80 1496.00,1760.00 1498.22,1760.44 1499.00,1761.00 1499.56,1761.78 1499.89,1762.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G23" type="priority" x="1500.00" y="1840.00" incLanes="H23G23_0 G22G23_0" intLanes=":G23_0_0 :G23_1_0 :G23_2_0 :G23_4_0" shape="1500.00,1847.20 1503.20,1847.20 1503.64,1844.98 1504.20,1844.20 1504.98,1843.64 1505.98,1843.31 1507.20,1843.20 1507.20,1840.00 1504.98,1839.56 1504.20,1839.00 1503.64,1838.22 1503.31,1837.22 1503.20,1836.00 1500.00,1836.00 1499.56,1838.22 1499.00,1839.00 1498.22,1839.56 1497.22,1839.89 1496.00,1840.00 1496.00,1843.20 1498.22,1843.64 1499.00,1844.20 1499.56,1844.98 1499.89,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G24" type="priority" x="1500.00" y="1920.00" incLanes="G23G24_0 F24G24_0" intLanes=":G24_0_0 :G24_1_0 :G24_2_0 :G24_4_0" shape="1500.00,1924.00 1503.20,1924.00 1503.64,1921.78 1504.20,1921.00 1504.98,1920.44 1505.98,1920.11 1507.20,1920.00 1507.20,1916.80 1504.98,1916.36 1504.20,1915.80 1503.64,1915.02 1503.31,1914.02 1503.20,1912.80 1500.00,1912.80 1499.56,1915.02 1499.00,1915.80 1498.22,1916.36 1497.22,1916.69 1496.00,1916.80 1496.00,1920.00 1498.22,1920.44 1499.00,1921.00 1499.56,1921.78 1499.89,1922.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G25" type="priority" x="1500.00" y="2000.00" incLanes="H25G25_0 G24G25_0" intLanes=":G25_0_0 :G25_1_0 :G25_2_0 :G25_4_0" shape="1500.00,2007.20 1503.20,2007.20 1503.64,2004.98 1504.20,2004.20 1504.98,2003.64 1505.98,2003.31 1507.20,2003.20 1507.20,2000.00 1504.98,1999.56 1504.20,1999.00 1503.64,1998.22 1503.31,1997.22 1503.20,1996.00 1500.00,1996.00 1499.56,1998.22 1499.00,1999.00 1498.22,1999.56 1497.22,1999.89 1496.00,2000.00 1496.00,2003.20 1498.22,2003.64 1499.00,2004.20 1499.56,2004.98 1499.89,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G26" type="priority" x="1500.00" y="2080.00" incLanes="G25G26_0 F26G26_0" intLanes=":G26_0_0 :G26_1_0 :G26_2_0 :G26_4_0" shape="1500.00,2084.00 1503.20,2084.00 1503.64,2081.78 1504.20,2081.00 1504.98,2080.44 1505.98,2080.11 1507.20,2080.00 1507.20,2076.80 1504.98,2076.36 1504.20,2075.80 1503.64,2075.02 1503.31,2074.02 1503.20,2072.80 1500.00,2072.80 1499.56,2075.02 1499.00,2075.80 1498.22,2076.36 1497.22,2076.69 1496.00,2076.80 1496.00,2080.00 1498.22,2080.44 1499.00,2081.00 1499.56,2081.78 1499.89,2082.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G27" type="priority" x="1500.00" y="2160.00" incLanes="H27G27_0 G26G27_0" intLanes=":G27_0_0 :G27_1_0 :G27_2_0 :G27_4_0" shape="1500.00,2167.20 1503.20,2167.20 1503.64,2164.98 1504.20,2164.20 1504.98,2163.64 1505.98,2163.31 1507.20,2163.20 1507.20,2160.00 1504.98,2159.56 1504.20,2159.00 1503.64,2158.22 1503.31,2157.22 1503.20,2156.00 1500.00,2156.00 1499.56,2158.22 1499.00,2159.00 1498.22,2159.56 1497.22,2159.89 1496.00,2160.00 1496.00,2163.20 1498.22,2163.64 1499.00,2164.20 1499.56,2164.98 1499.89,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G28" type="priority" x="1500.00" y="2240.00" incLanes="G27G28_0 F28G28_0" intLanes=":G28_0_0 :G28_1_0 :G28_2_0 :G28_4_0" shape="1500.00,2244.00 1503.20,2244.00 1503.64,2241.78 1504.20,2241.00 1504.98,2240.44 1505.98,2240.11 1507.20,2240.00 1507.20,2236.80 1504.98,2236.36 1504.20,2235.80 1503.64,2235.02 1503.31,2234.02 1503.20,2232.80 1500.00,2232.80 1499.56,2235.02 1499.00,2235.80 1498.22,2236.36 1497.22,2236.69 1496.00,2236.80 1496.00,2240.00 1498.22,2240.44 1499.00,2241.00 1499.56,2241.78 1499.89,2242.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G29" type="priority" x="1500.00" y="2320.00" incLanes="H29G29_0 G28G29_0" intLanes=":G29_0_0 :G29_1_0 :G29_2_0 :G29_4_0" shape="1500.00,2327.20 1503.20,2327.20 1503.64,2324.98 1504.20,2324.20 1504.98,2323.64 1505.98,2323.31 1507.20,2323.20 1507.20,2320.00 1504.98,2319.56 1504.20,2319.00 1503.64,2318.22 1503.31,2317.22 1503.20,2316.00 1500.00,2316.00 1499.56,2318.22 1499.00,2319.00 1498.22,2319.56 1497.22,2319.89 1496.00,2320.00 1496.00,2323.20 1498.22,2323.64 1499.00,2324.20 1499.56,2324.98 1499.89,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G3" type="priority" x="1500.00" y="240.00" incLanes="H3G3_0 G2G3_0" intLanes=":G3_0_0 :G3_1_0 :G3_2_0 :G3_4_0" shape="1500.00,247.20 1503.20,247.20 1503.64,244.98 1504.20,244.20 1504.98,243.64 1505.98,243.31 1507.20,243.20 1507.20,240.00 1504.98,239.56 1504.20,239.00 1503.64,238.22 1503.31,237.22 1503.20,236.00 1500.00,236.00 1499.56,238.22 1499.00,239.00 1498.22,239.56 1497.22,239.89 1496.00,240.00 1496.00,243.20 1498.22,243.64 1499.00,244.20 1499.56,244.98 1499.89,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G30" type="priority" x="1500.00" y="2400.00" incLanes="H30G30_0 G29G30_0 F30G30_0" intLanes=":G30_0_0 :G30_1_0 :G30_2_0 :G30_3_0" shape="1507.20,2403.20 1507.20,2396.80 1504.98,2396.36 1504.20,2395.80 1503.64,2395.02 1503.31,2394.02 1503.20,2392.80 1500.00,2392.80 1499.56,2395.02 1499.00,2395.80 1498.22,2396.36 1497.22,2396.69 1496.00,2396.80 1496.00,2403.20">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="G4" type="priority" x="1500.00" y="320.00" incLanes="G3G4_0 F4G4_0" intLanes=":G4_0_0 :G4_1_0 :G4_2_0 :G4_4_0" shape="1500.00,324.00 1503.20,324.00 1503.64,321.78 1504.20,321.00 1504.98,320.44 1505.98,320.11 1507.20,320.00 1507.20,316.80 1504.98,316.36 1504.20,315.80 1503.64,315.02 1503.31,314.02 1503.20,312.80 1500.00,312.80 1499.56,315.02 1499.00,315.80 1498.22,316.36 1497.22,316.69 1496.00,316.80 1496.00,320.00 1498.22,320.44 1499.00,321.00 1499.56,321.78 1499.89,322.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G5" type="priority" x="1500.00" y="400.00" incLanes="H5G5_0 G4G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_2_0 :G5_4_0" shape="1500.00,407.20 1503.20,407.20 1503.64,404.98 1504.20,404.20 1504.98,403.64 1505.98,403.31 1507.20,403.20 1507.20,400.00 1504.98,399.56 1504.20,399.00 1503.64,398.22 1503.31,397.22 1503.20,396.00 1500.00,396.00 1499.56,398.22 1499.00,399.00 1498.22,399.56 1497.22,399.89 1496.00,400.00 1496.00,403.20 1498.22,403.64 1499.00,404.20 1499.56,404.98 1499.89,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G6" type="priority" x="1500.00" y="480.00" incLanes="G5G6_0 F6G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_2_0 :G6_4_0" shape="1500.00,484.00 1503.20,484.00 1503.64,481.78 1504.20,481.00 1504.98,480.44 1505.98,480.11 1507.20,480.00 1507.20,476.80 1504.98,476.36 1504.20,475.80 1503.64,475.02 1503.31,474.02 1503.20,472.80 1500.00,472.80 1499.56,475.02 1499.00,475.80 1498.22,476.36 1497.22,476.69 1496.00,476.80 1496.00,480.00 1498.22,480.44 1499.00,481.00 1499.56,481.78 1499.89,482.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G7" type="priority" x="1500.00" y="560.00" incLanes="H7G7_0 G6G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_2_0 :G7_4_0" shape="1500.00,567.20 1503.20,567.20 1503.64,564.98 1504.20,564.20 1504.98,563.64 1505.98,563.31 1507.20,563.20 1507.20,560.00 1504.98,559.56 1504.20,559.00 1503.64,558.22 1503.31,557.22 1503.20,556.00 1500.00,556.00 1499.56,558.22 1499.00,559.00 1498.22,559.56 1497.22,559.89 1496.00,560.00 1496.00,563.20 1498.22,563.64 1499.00,564.20 1499.56,564.98 1499.89,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G8" type="priority" x="1500.00" y="640.00" incLanes="G7G8_0 F8G8_0" intLanes=":G8_0_0 :G8_1_0 :G8_2_0 :G8_4_0" shape="1500.00,644.00 1503.20,644.00 1503.64,641.78 1504.20,641.00 1504.98,640.44 1505.98,640.11 1507.20,640.00 1507.20,636.80 1504.98,636.36 1504.20,635.80 1503.64,635.02 1503.31,634.02 1503.20,632.80 1500.00,632.80 1499.56,635.02 1499.00,635.80 1498.22,636.36 1497.22,636.69 1496.00,636.80 1496.00,640.00 1498.22,640.44 1499.00,641.00 1499.56,641.78 1499.89,642.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="G9" type="priority" x="1500.00" y="720.00" incLanes="H9G9_0 G8G9_0" intLanes=":G9_0_0 :G9_1_0 :G9_2_0 :G9_4_0" shape="1500.00,727.20 1503.20,727.20 1503.64,724.98 1504.20,724.20 1504.98,723.64 1505.98,723.31 1507.20,723.20 1507.20,720.00 1504.98,719.56 1504.20,719.00 1503.64,718.22 1503.31,717.22 1503.20,716.00 1500.00,716.00 1499.56,718.22 1499.00,719.00 1498.22,719.56 1497.22,719.89 1496.00,720.00 1496.00,723.20 1498.22,723.64 1499.00,724.20 1499.56,724.98 1499.89,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H0" type="priority" x="1750.00" y="0.00" incLanes="H1H0_0 G0H0_0" intLanes=":H0_0_0 :H0_3_0 :H0_2_0" shape="1746.80,7.20 1750.00,7.20 1750.11,5.00 1750.44,3.20 1751.00,1.80 1751.78,0.80 1752.78,0.20 1754.00,0.00 1754.00,-3.20 1742.80,-3.20 1742.80,3.20 1745.02,3.64 1745.80,4.20 1746.36,4.98 1746.69,5.98">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="H1" type="priority" x="1750.00" y="80.00" incLanes="H2H1_0 I1H1_0" intLanes=":H1_0_0 :H1_1_0 :H1_2_0 :H1_4_0" shape="1746.80,87.20 1750.00,87.20 1750.44,84.98 1751.00,84.20 1751.78,83.64 1752.78,83.31 1754.00,83.20 1754.00,80.00 1751.78,79.56 1751.00,79.00 1750.44,78.22 1750.11,77.22 1750.00,76.00 1746.80,76.00 1746.36,78.22 1745.80,79.00 1745.02,79.56 1744.02,79.89 1742.80,80.00 1742.80,83.20 1745.02,83.64 1745.80,84.20 1746.36,84.98 1746.69,85.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H10" type="priority" x="1750.00" y="800.00" incLanes="H11H10_0 I10H10_0 G10H10_0" intLanes=":H10_0_0 :H10_1_0 :H10_2_0 :H10_3_0 :H10_7_0 :H10_5_0 :H10_6_0" shape="1746.80,807.20 1750.00,807.20 1750.44,804.98 1751.00,804.20 1751.78,803.64 1752.78,803.31 1754.00,803.20 1754.00,796.80 1751.78,796.36 1751.00,795.80 1750.44,795.02 1750.11,794.02 1750.00,792.80 1746.80,792.80 1746.36,795.02 1745.80,795.80 1745.02,796.36 1744.02,796.69 1742.80,796.80 1742.80,803.20 1745.02,803.64 1745.80,804.20 1746.36,804.98 1746.69,805.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="H11" type="priority" x="1750.00" y="880.00" incLanes="H12H11_0 I11H11_0" intLanes=":H11_0_0 :H11_1_0 :H11_2_0 :H11_4_0" shape="1746.80,887.20 1750.00,887.20 1750.44,884.98 1751.00,884.20 1751.78,883.64 1752.78,883.31 1754.00,883.20 1754.00,880.00 1751.78,879.56 1751.00,879.00 1750.44,878.22 1750.11,877.22 1750.00,876.00 1746.80,876.00 1746.36,878.22 1745.80,879.00 1745.02,879.56 1744.02,879.89 1742.80,880.00 1742.80,883.20 1745.02,883.64 1745.80,884.20 1746.36,884.98 1746.69,885.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H12" type="priority" x="1750.00" y="960.00" incLanes="H13H12_0 G12H12_0" intLanes=":H12_0_0 :H12_4_0 :H12_2_0 :H12_3_0" shape="1746.80,964.00 1750.00,964.00 1750.44,961.78 1751.00,961.00 1751.78,960.44 1752.78,960.11 1754.00,960.00 1754.00,956.80 1751.78,956.36 1751.00,955.80 1750.44,955.02 1750.11,954.02 1750.00,952.80 1746.80,952.80 1746.36,955.02 1745.80,955.80 1745.02,956.36 1744.02,956.69 1742.80,956.80 1742.80,960.00 1745.02,960.44 1745.80,961.00 1746.36,961.78 1746.69,962.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H13" type="priority" x="1750.00" y="1040.00" incLanes="H14H13_0 I13H13_0" intLanes=":H13_0_0 :H13_1_0 :H13_2_0 :H13_4_0" shape="1746.80,1047.20 1750.00,1047.20 1750.44,1044.98 1751.00,1044.20 1751.78,1043.64 1752.78,1043.31 1754.00,1043.20 1754.00,1040.00 1751.78,1039.56 1751.00,1039.00 1750.44,1038.22 1750.11,1037.22 1750.00,1036.00 1746.80,1036.00 1746.36,1038.22 1745.80,1039.00 1745.02,1039.56 1744.02,1039.89 1742.80,1040.00 1742.80,1043.20 1745.02,1043.64 1745.80,1044.20 1746.36,1044.98 1746.69,1045.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H14" type="priority" x="1750.00" y="1120.00" incLanes="H15H14_0 G14H14_0" intLanes=":H14_0_0 :H14_4_0 :H14_2_0 :H14_3_0" shape="1746.80,1124.00 1750.00,1124.00 1750.44,1121.78 1751.00,1121.00 1751.78,1120.44 1752.78,1120.11 1754.00,1120.00 1754.00,1116.80 1751.78,1116.36 1751.00,1115.80 1750.44,1115.02 1750.11,1114.02 1750.00,1112.80 1746.80,1112.80 1746.36,1115.02 1745.80,1115.80 1745.02,1116.36 1744.02,1116.69 1742.80,1116.80 1742.80,1120.00 1745.02,1120.44 1745.80,1121.00 1746.36,1121.78 1746.69,1122.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H15" type="priority" x="1750.00" y="1200.00" incLanes="H16H15_0 I15H15_0" intLanes=":H15_0_0 :H15_1_0 :H15_2_0 :H15_4_0" shape="1746.80,1207.20 1750.00,1207.20 1750.44,1204.98 1751.00,1204.20 1751.78,1203.64 1752.78,1203.31 1754.00,1203.20 1754.00,1200.00 1751.78,1199.56 1751.00,1199.00 1750.44,1198.22 1750.11,1197.22 1750.00,1196.00 1746.80,1196.00 1746.36,1198.22 1745.80,1199.00 1745.02,1199.56 1744.02,1199.89 1742.80,1200.00 1742.80,1203.20 1745.02,1203.64 1745.80,1204.20 1746.36,1204.98 1746.69,1205.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H16" type="priority" x="1750.00" y="1280.00" incLanes="H17H16_0 G16H16_0" intLanes=":H16_0_0 :H16_4_0 :H16_2_0 :H16_3_0" shape="1746.80,1284.00 1750.00,1284.00 1750.44,1281.78 1751.00,1281.00 1751.78,1280.44 1752.78,1280.11 1754.00,1280.00 1754.00,1276.80 1751.78,1276.36 1751.00,1275.80 1750.44,1275.02 1750.11,1274.02 1750.00,1272.80 1746.80,1272.80 1746.36,1275.02 1745.80,1275.80 1745.02,1276.36 1744.02,1276.69 1742.80,1276.80 1742.80,1280.00 1745.02,1280.44 1745.80,1281.00 1746.36,1281.78 1746.69,1282.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H17" type="priority" x="1750.00" y="1360.00" incLanes="H18H17_0 I17H17_0" intLanes=":H17_0_0 :H17_1_0 :H17_2_0 :H17_4_0" shape="1746.80,1367.20 1750.00,1367.20 1750.44,1364.98 1751.00,1364.20 1751.78,1363.64 1752.78,1363.31 1754.00,1363.20 1754.00,1360.00 1751.78,1359.56 1751.00,1359.00 1750.44,1358.22 1750.11,1357.22 1750.00,1356.00 1746.80,1356.00 1746.36,1358.22 1745.80,1359.00 1745.02,1359.56 1744.02,1359.89 1742.80,1360.00 1742.80,1363.20 1745.02,1363.64 1745.80,1364.20 1746.36,1364.98 1746.69,1365.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H18" type="priority" x="1750.00" y="1440.00" incLanes="H19H18_0 G18H18_0" intLanes=":H18_0_0 :H18_4_0 :H18_2_0 :H18_3_0" shape="1746.80,1444.00 1750.00,1444.00 1750.44,1441.78 1751.00,1441.00 1751.78,1440.44 1752.78,1440.11 1754.00,1440.00 1754.00,1436.80 1751.78,1436.36 1751.00,1435.80 1750.44,1435.02 1750.11,1434.02 1750.00,1432.80 1746.80,1432.80 1746.36,1435.02 1745.80,1435.80 1745.02,1436.36 1744.02,1436.69 1742.80,1436.80 1742.80,1440.00 1745.02,1440.44 1745.80,1441.00 1746.36,1441.78 1746.69,1442.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H19" type="priority" x="1750.00" y="1520.00" incLanes="H20H19_0 I19H19_0" intLanes=":H19_0_0 :H19_1_0 :H19_2_0 :H19_4_0" shape="1746.80,1527.20 1750.00,1527.20 1750.44,1524.98 1751.00,1524.20 1751.78,1523.64 1752.78,1523.31 1754.00,1523.20 1754.00,1520.00 1751.78,1519.56 1751.00,1519.00 1750.44,1518.22 1750.11,1517.22 1750.00,1516.00 1746.80,1516.00 1746.36,1518.22 1745.80,1519.00 1745.02,1519.56 1744.02,1519.89 1742.80,1520.00 1742.80,1523.20 1745.02,1523.64 1745.80,1524.20 1746.36,1524.98 1746.69,1525.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H2" type="priority" x="1750.00" y="160.00" incLanes="H3H2_0 G2H2_0" intLanes=":H2_0_0 :H2_4_0 :H2_2_0 :H2_3_0" shape="1746.80,164.00 1750.00,164.00 1750.44,161.78 1751.00,161.00 1751.78,160.44 1752.78,160.11 1754.00,160.00 1754.00,156.80 1751.78,156.36 1751.00,155.80 1750.44,155.02 1750.11,154.02 1750.00,152.80 1746.80,152.80 1746.36,155.02 1745.80,155.80 1745.02,156.36 1744.02,156.69 1742.80,156.80 1742.80,160.00 1745.02,160.44 1745.80,161.00 1746.36,161.78 1746.69,162.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H20" type="priority" x="1750.00" y="1600.00" incLanes="H21H20_0 I20H20_0 G20H20_0" intLanes=":H20_0_0 :H20_1_0 :H20_2_0 :H20_3_0 :H20_7_0 :H20_5_0 :H20_6_0" shape="1746.80,1607.20 1750.00,1607.20 1750.44,1604.98 1751.00,1604.20 1751.78,1603.64 1752.78,1603.31 1754.00,1603.20 1754.00,1596.80 1751.78,1596.36 1751.00,1595.80 1750.44,1595.02 1750.11,1594.02 1750.00,1592.80 1746.80,1592.80 1746.36,1595.02 1745.80,1595.80 1745.02,1596.36 1744.02,1596.69 1742.80,1596.80 1742.80,1603.20 1745.02,1603.64 1745.80,1604.20 1746.36,1604.98 1746.69,1605.98">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1011000" foes="1011000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="1100000" foes="1100110" cont="1"/>
        <request index="5" response="0000000" foes="0010010" cont="0"/>
        <request index="6" response="0000000" foes="0010110" cont="0"/>
    </junction>
    <junction id="H21" type="priority" x="1750.00" y="1680.00" incLanes="H22H21_0 I21H21_0" intLanes=":H21_0_0 :H21_1_0 :H21_2_0 :H21_4_0" shape="1746.80,1687.20 1750.00,1687.20 1750.44,1684.98 1751.00,1684.20 1751.78,1683.64 1752.78,1683.31 1754.00,1683.20 1754.00,1680.00 1751.78,1679.56 1751.00,1679.00 1750.44,1678.22 1750.11,1677.22 1750.00,1676.00 1746.80,1676.00 1746.36,1678.22 1745.80,1679.00 1745.02,1679.56 1744.02,1679.89 1742.80,1680.00 1742.80,1683.20 1745.02,1683.64 1745.80,1684.20 1746.36,1684.98 1746.69,1685.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H22" type="priority" x="1750.00" y="1760.00" incLanes="H23H22_0 G22H22_0" intLanes=":H22_0_0 :H22_4_0 :H22_2_0 :H22_3_0" shape="1746.80,1764.00 1750.00,1764.00 1750.44,1761.78 1751.00,1761.00 1751.78,1760.44 1752.78,1760.11 1754.00,1760.00 1754.00,1756.80 1751.78,1756.36 1751.00,1755.80 1750.44,1755.02 1750.11,1754.02 1750.00,1752.80 1746.80,1752.80 1746.36,1755.02 1745.80,1755.80 1745.02,1756.36 1744.02,1756.69 1742.80,1756.80 1742.80,1760.00 1745.02,1760.44 1745.80,1761.00 1746.36,1761.78 1746.69,1762.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H23" type="priority" x="1750.00" y="1840.00" incLanes="H24H23_0 I23H23_0" intLanes=":H23_0_0 :H23_1_0 :H23_2_0 :H23_4_0" shape="1746.80,1847.20 1750.00,1847.20 1750.44,1844.98 1751.00,1844.20 1751.78,1843.64 1752.78,1843.31 1754.00,1843.20 1754.00,1840.00 1751.78,1839.56 1751.00,1839.00 1750.44,1838.22 1750.11,1837.22 1750.00,1836.00 1746.80,1836.00 1746.36,1838.22 1745.80,1839.00 1745.02,1839.56 1744.02,1839.89 1742.80,1840.00 1742.80,1843.20 1745.02,1843.64 1745.80,1844.20 1746.36,1844.98 1746.69,1845.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H24" type="priority" x="1750.00" y="1920.00" incLanes="H25H24_0 G24H24_0" intLanes=":H24_0_0 :H24_4_0 :H24_2_0 :H24_3_0" shape="1746.80,1924.00 1750.00,1924.00 1750.44,1921.78 1751.00,1921.00 1751.78,1920.44 1752.78,1920.11 1754.00,1920.00 1754.00,1916.80 1751.78,1916.36 1751.00,1915.80 1750.44,1915.02 1750.11,1914.02 1750.00,1912.80 1746.80,1912.80 1746.36,1915.02 1745.80,1915.80 1745.02,1916.36 1744.02,1916.69 1742.80,1916.80 1742.80,1920.00 1745.02,1920.44 1745.80,1921.00 1746.36,1921.78 1746.69,1922.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H25" type="priority" x="1750.00" y="2000.00" incLanes="H26H25_0 I25H25_0" intLanes=":H25_0_0 :H25_1_0 :H25_2_0 :H25_4_0" shape="1746.80,2007.20 1750.00,2007.20 1750.44,2004.98 1751.00,2004.20 1751.78,2003.64 1752.78,2003.31 1754.00,2003.20 1754.00,2000.00 1751.78,1999.56 1751.00,1999.00 1750.44,1998.22 1750.11,1997.22 1750.00,1996.00 1746.80,1996.00 1746.36,1998.22 1745.80,1999.00 1745.02,1999.56 1744.02,1999.89 1742.80,2000.00 1742.80,2003.20 1745.02,2003.64 1745.80,2004.20 1746.36,2004.98 1746.69,2005.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H26" type="priority" x="1750.00" y="2080.00" incLanes="H27H26_0 G26H26_0" intLanes=":H26_0_0 :H26_4_0 :H26_2_0 :H26_3_0" shape="1746.80,2084.00 1750.00,2084.00 1750.44,2081.78 1751.00,2081.00 1751.78,2080.44 1752.78,2080.11 1754.00,2080.00 1754.00,2076.80 1751.78,2076.36 1751.00,2075.80 1750.44,2075.02 1750.11,2074.02 1750.00,2072.80 1746.80,2072.80 1746.36,2075.02 1745.80,2075.80 1745.02,2076.36 1744.02,2076.69 1742.80,2076.80 1742.80,2080.00 1745.02,2080.44 1745.80,2081.00 1746.36,2081.78 1746.69,2082.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H27" type="priority" x="1750.00" y="2160.00" incLanes="H28H27_0 I27H27_0" intLanes=":H27_0_0 :H27_1_0 :H27_2_0 :H27_4_0" shape="1746.80,2167.20 1750.00,2167.20 1750.44,2164.98 1751.00,2164.20 1751.78,2163.64 1752.78,2163.31 1754.00,2163.20 1754.00,2160.00 1751.78,2159.56 1751.00,2159.00 1750.44,2158.22 1750.11,2157.22 1750.00,2156.00 1746.80,2156.00 1746.36,2158.22 1745.80,2159.00 1745.02,2159.56 1744.02,2159.89 1742.80,2160.00 1742.80,2163.20 1745.02,2163.64 1745.80,2164.20 1746.36,2164.98 1746.69,2165.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H28" type="priority" x="1750.00" y="2240.00" incLanes="H29H28_0 G28H28_0" intLanes=":H28_0_0 :H28_4_0 :H28_2_0 :H28_3_0" shape="1746.80,2244.00 1750.00,2244.00 1750.44,2241.78 1751.00,2241.00 1751.78,2240.44 1752.78,2240.11 1754.00,2240.00 1754.00,2236.80 1751.78,2236.36 1751.00,2235.80 1750.44,2235.02 1750.11,2234.02 1750.00,2232.80 1746.80,2232.80 1746.36,2235.02 1745.80,2235.80 1745.02,2236.36 1744.02,2236.69 1742.80,2236.80 1742.80,2240.00 1745.02,2240.44 1745.80,2241.00 1746.36,2241.78 1746.69,2242.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H29" type="priority" x="1750.00" y="2320.00" incLanes="H30H29_0 I29H29_0" intLanes=":H29_0_0 :H29_1_0 :H29_2_0 :H29_4_0" shape="1746.80,2327.20 1750.00,2327.20 1750.44,2324.98 1751.00,2324.20 1751.78,2323.64 1752.78,2323.31 1754.00,2323.20 1754.00,2320.00 1751.78,2319.56 1751.00,2319.00 1750.44,2318.22 1750.11,2317.22 1750.00,2316.00 1746.80,2316.00 1746.36,2318.22 1745.80,2319.00 1745.02,2319.56 1744.02,2319.89 1742.80,2320.00 1742.80,2323.20 1745.02,2323.64 1745.80,2324.20 1746.36,2324.98 1746.69,2325.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H3" type="priority" x="1750.00" y="240.00" incLanes="H4H3_0 I3H3_0" intLanes=":H3_0_0 :H3_1_0 :H3_2_0 :H3_4_0" shape="1746.80,247.20 1750.00,247.20 1750.44,244.98 1751.00,244.20 1751.78,243.64 1752.78,243.31 1754.00,243.20 1754.00,240.00 1751.78,239.56 1751.00,239.00 1750.44,238.22 1750.11,237.22 1750.00,236.00 1746.80,236.00 1746.36,238.22 1745.80,239.00 1745.02,239.56 1744.02,239.89 1742.80,240.00 1742.80,243.20 1745.02,243.64 1745.80,244.20 1746.36,244.98 1746.69,245.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H30" type="priority" x="1750.00" y="2400.00" incLanes="I30H30_0 G30H30_0" intLanes=":H30_0_0 :H30_3_0 :H30_2_0" shape="1754.00,2403.20 1754.00,2400.00 1751.78,2399.20 1751.00,2398.20 1750.44,2396.80 1750.11,2395.00 1750.00,2392.80 1746.80,2392.80 1746.36,2395.02 1745.80,2395.80 1745.02,2396.36 1744.02,2396.69 1742.80,2396.80 1742.80,2403.20">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="H4" type="priority" x="1750.00" y="320.00" incLanes="H5H4_0 G4H4_0" intLanes=":H4_0_0 :H4_4_0 :H4_2_0 :H4_3_0" shape="1746.80,324.00 1750.00,324.00 1750.44,321.78 1751.00,321.00 1751.78,320.44 1752.78,320.11 1754.00,320.00 1754.00,316.80 1751.78,316.36 1751.00,315.80 1750.44,315.02 1750.11,314.02 1750.00,312.80 1746.80,312.80 1746.36,315.02 1745.80,315.80 1745.02,316.36 1744.02,316.69 1742.80,316.80 1742.80,320.00 1745.02,320.44 1745.80,321.00 1746.36,321.78 1746.69,322.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H5" type="priority" x="1750.00" y="400.00" incLanes="H6H5_0 I5H5_0" intLanes=":H5_0_0 :H5_1_0 :H5_2_0 :H5_4_0" shape="1746.80,407.20 1750.00,407.20 1750.44,404.98 1751.00,404.20 1751.78,403.64 1752.78,403.31 1754.00,403.20 1754.00,400.00 1751.78,399.56 1751.00,399.00 1750.44,398.22 1750.11,397.22 1750.00,396.00 1746.80,396.00 1746.36,398.22 1745.80,399.00 1745.02,399.56 1744.02,399.89 1742.80,400.00 1742.80,403.20 1745.02,403.64 1745.80,404.20 1746.36,404.98 1746.69,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H6" type="priority" x="1750.00" y="480.00" incLanes="H7H6_0 G6H6_0" intLanes=":H6_0_0 :H6_4_0 :H6_2_0 :H6_3_0" shape="1746.80,484.00 1750.00,484.00 1750.44,481.78 1751.00,481.00 1751.78,480.44 1752.78,480.11 1754.00,480.00 1754.00,476.80 1751.78,476.36 1751.00,475.80 1750.44,475.02 1750.11,474.02 1750.00,472.80 1746.80,472.80 1746.36,475.02 1745.80,475.80 1745.02,476.36 1744.02,476.69 1742.80,476.80 1742.80,480.00 1745.02,480.44 1745.80,481.00 1746.36,481.78 1746.69,482.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H7" type="priority" x="1750.00" y="560.00" incLanes="H8H7_0 I7H7_0" intLanes=":H7_0_0 :H7_1_0 :H7_2_0 :H7_4_0" shape="1746.80,567.20 1750.00,567.20 1750.44,564.98 1751.00,564.20 1751.78,563.64 1752.78,563.31 1754.00,563.20 1754.00,560.00 1751.78,559.56 1751.00,559.00 1750.44,558.22 1750.11,557.22 1750.00,556.00 1746.80,556.00 1746.36,558.22 1745.80,559.00 1745.02,559.56 1744.02,559.89 1742.80,560.00 1742.80,563.20 1745.02,563.64 1745.80,564.20 1746.36,564.98 1746.69,565.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="H8" type="priority" x="1750.00" y="640.00" incLanes="H9H8_0 G8H8_0" intLanes=":H8_0_0 :H8_4_0 :H8_2_0 :H8_3_0" shape="1746.80,644.00 1750.00,644.00 1750.44,641.78 1751.00,641.00 1751.78,640.44 1752.78,640.11 1754.00,640.00 1754.00,636.80 1751.78,636.36 1751.00,635.80 1750.44,635.02 1750.11,634.02 1750.00,632.80 1746.80,632.80 1746.36,635.02 1745.80,635.80 1745.02,636.36 1744.02,636.69 1742.80,636.80 1742.80,640.00 1745.02,640.44 1745.80,641.00 1746.36,641.78 1746.69,642.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="H9" type="priority" x="1750.00" y="720.00" incLanes="H10H9_0 I9H9_0" intLanes=":H9_0_0 :H9_1_0 :H9_2_0 :H9_4_0" shape="1746.80,727.20 1750.00,727.20 1750.44,724.98 1751.00,724.20 1751.78,723.64 1752.78,723.31 1754.00,723.20 1754.00,720.00 1751.78,719.56 1751.00,719.00 1750.44,718.22 1750.11,717.22 1750.00,716.00 1746.80,716.00 1746.36,718.22 1745.80,719.00 1745.02,719.56 1744.02,719.89 1742.80,720.00 1742.80,723.20 1745.02,723.64 1745.80,724.20 1746.36,724.98 1746.69,725.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="I0" type="priority" x="2000.00" y="0.00" incLanes="H0I0_0" intLanes=":I0_0_0" shape="2000.00,0.00 2003.20,0.00 2002.84,-1.78 2002.40,-2.40 2001.78,-2.84 2000.98,-3.11 2000.00,-3.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="I1" type="priority" x="2000.00" y="80.00" incLanes="I0I1_0" intLanes=":I1_0_0 :I1_1_0" shape="2000.00,87.20 2003.20,87.20 2003.20,76.00 2000.00,76.00 1999.56,78.22 1999.00,79.00 1998.22,79.56 1997.22,79.89 1996.00,80.00 1996.00,83.20 1998.22,83.64 1999.00,84.20 1999.56,84.98 1999.89,85.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I10" type="priority" x="2000.00" y="800.00" incLanes="I9I10_0 H10I10_0" intLanes=":I10_0_0 :I10_1_0 :I10_3_0" shape="2000.00,804.70 2003.20,804.70 2003.20,795.30 2000.00,795.30 1999.83,796.13 1999.62,796.42 1999.33,796.63 1998.96,796.76 1998.50,796.80 1998.50,803.20 1999.33,803.37 1999.62,803.58 1999.83,803.87 1999.96,804.24">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="1"/>
    </junction>
    <junction id="I11" type="priority" x="2000.00" y="880.00" incLanes="I10I11_0" intLanes=":I11_0_0 :I11_1_0" shape="2000.00,887.20 2003.20,887.20 2003.20,876.00 2000.00,876.00 1999.56,878.22 1999.00,879.00 1998.22,879.56 1997.22,879.89 1996.00,880.00 1996.00,883.20 1998.22,883.64 1999.00,884.20 1999.56,884.98 1999.89,885.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I12" type="priority" x="2000.00" y="960.00" incLanes="I11I12_0 H12I12_0" intLanes=":I12_0_0 :I12_2_0" shape="2000.00,964.00 2003.20,964.00 2003.20,952.80 2000.00,952.80 1999.56,955.02 1999.00,955.80 1998.22,956.36 1997.22,956.69 1996.00,956.80 1996.00,960.00 1998.22,960.44 1999.00,961.00 1999.56,961.78 1999.89,962.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I13" type="priority" x="2000.00" y="1040.00" incLanes="I12I13_0" intLanes=":I13_0_0 :I13_1_0" shape="2000.00,1047.20 2003.20,1047.20 2003.20,1036.00 2000.00,1036.00 1999.56,1038.22 1999.00,1039.00 1998.22,1039.56 1997.22,1039.89 1996.00,1040.00 1996.00,1043.20 1998.22,1043.64 1999.00,1044.20 1999.56,1044.98 1999.89,1045.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I14" type="priority" x="2000.00" y="1120.00" incLanes="I13I14_0 H14I14_0" intLanes=":I14_0_0 :I14_2_0" shape="2000.00,1124.00 2003.20,1124.00 2003.20,1112.80 2000.00,1112.80 1999.56,1115.02 1999.00,1115.80 1998.22,1116.36 1997.22,1116.69 1996.00,1116.80 1996.00,1120.00 1998.22,1120.44 1999.00,1121.00 1999.56,1121.78 1999.89,1122.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I15" type="priority" x="2000.00" y="1200.00" incLanes="I14I15_0" intLanes=":I15_0_0 :I15_1_0" shape="2000.00,1207.20 2003.20,1207.20 2003.20,1196.00 2000.00,1196.00 1999.56,1198.22 1999.00,1199.00 1998.22,1199.56 1997.22,1199.89 1996.00,1200.00 1996.00,1203.20 1998.22,1203.64 1999.00,1204.20 1999.56,1204.98 1999.89,1205.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I16" type="priority" x="2000.00" y="1280.00" incLanes="I15I16_0 H16I16_0" intLanes=":I16_0_0 :I16_2_0" shape="2000.00,1284.00 2003.20,1284.00 2003.20,1272.80 2000.00,1272.80 1999.56,1275.02 1999.00,1275.80 1998.22,1276.36 1997.22,1276.69 1996.00,1276.80 1996.00,1280.00 1998.22,1280.44 1999.00,1281.00 1999.56,1281.78 1999.89,1282.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I17" type="priority" x="2000.00" y="1360.00" incLanes="I16I17_0" intLanes=":I17_0_0 :I17_1_0" shape="2000.00,1367.20 2003.20,1367.20 2003.20,1356.00 2000.00,1356.00 1999.56,1358.22 1999.00,1359.00 1998.22,1359.56 1997.22,1359.89 1996.00,1360.00 1996.00,1363.20 1998.22,1363.64 1999.00,1364.20 1999.56,1364.98 1999.89,1365.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I18" type="priority" x="2000.00" y="1440.00" incLanes="I17I18_0 H18I18_0" intLanes=":I18_0_0 :I18_2_0" shape="2000.00,1444.00 2003.20,1444.00 2003.20,1432.80 2000.00,1432.80 1999.56,1435.02 1999.00,1435.80 1998.22,1436.36 1997.22,1436.69 1996.00,1436.80 1996.00,1440.00 1998.22,1440.44 1999.00,1441.00 1999.56,1441.78 1999.89,1442.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I19" type="priority" x="2000.00" y="1520.00" incLanes="I18I19_0" intLanes=":I19_0_0 :I19_1_0" shape="2000.00,1527.20 2003.20,1527.20 2003.20,1516.00 2000.00,1516.00 1999.56,1518.22 1999.00,1519.00 1998.22,1519.56 1997.22,1519.89 1996.00,1520.00 1996.00,1523.20 1998.22,1523.64 1999.00,1524.20 1999.56,1524.98 1999.89,1525.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I2" type="priority" x="2000.00" y="160.00" incLanes="I1I2_0 H2I2_0" intLanes=":I2_0_0 :I2_2_0" shape="2000.00,164.00 2003.20,164.00 2003.20,152.80 2000.00,152.80 1999.56,155.02 1999.00,155.80 1998.22,156.36 1997.22,156.69 1996.00,156.80 1996.00,160.00 1998.22,160.44 1999.00,161.00 1999.56,161.78 1999.89,162.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I20" type="priority" x="2000.00" y="1600.00" incLanes="I19I20_0 H20I20_0" intLanes=":I20_0_0 :I20_1_0 :I20_3_0" shape="2000.00,1604.70 2003.20,1604.70 2003.20,1595.30 2000.00,1595.30 1999.83,1596.13 1999.62,1596.43 1999.33,1596.63 1998.96,1596.76 1998.50,1596.80 1998.50,1603.20 1999.33,1603.37 1999.62,1603.57 1999.83,1603.87 1999.96,1604.24">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="1"/>
    </junction>
    <junction id="I21" type="priority" x="2000.00" y="1680.00" incLanes="I20I21_0" intLanes=":I21_0_0 :I21_1_0" shape="2000.00,1687.20 2003.20,1687.20 2003.20,1676.00 2000.00,1676.00 1999.56,1678.22 1999.00,1679.00 1998.22,1679.56 1997.22,1679.89 1996.00,1680.00 1996.00,1683.20 1998.22,1683.64 1999.00,1684.20 1999.56,1684.98 1999.89,1685.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I22" type="priority" x="2000.00" y="1760.00" incLanes="I21I22_0 H22I22_0" intLanes=":I22_0_0 :I22_2_0" shape="2000.00,1764.00 2003.20,1764.00 2003.20,1752.80 2000.00,1752.80 1999.56,1755.02 1999.00,1755.80 1998.22,1756.36 1997.22,1756.69 1996.00,1756.80 1996.00,1760.00 1998.22,1760.44 1999.00,1761.00 1999.56,1761.78 1999.89,1762.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I23" type="priority" x="2000.00" y="1840.00" incLanes="I22I23_0" intLanes=":I23_0_0 :I23_1_0" shape="2000.00,1847.20 2003.20,1847.20 2003.20,1836.00 2000.00,1836.00 1999.56,1838.22 1999.00,1839.00 1998.22,1839.56 1997.22,1839.89 1996.00,1840.00 1996.00,1843.20 1998.22,1843.64 1999.00,1844.20 1999.56,1844.98 1999.89,1845.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I24" type="priority" x="2000.00" y="1920.00" incLanes="I23I24_0 H24I24_0" intLanes=":I24_0_0 :I24_2_0" shape="2000.00,1924.00 2003.20,1924.00 2003.20,1912.80 2000.00,1912.80 1999.56,1915.02 1999.00,1915.80 1998.22,1916.36 1997.22,1916.69 1996.00,1916.80 1996.00,1920.00 1998.22,1920.44 1999.00,1921.00 1999.56,1921.78 1999.89,1922.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I25" type="priority" x="2000.00" y="2000.00" incLanes="I24I25_0" intLanes=":I25_0_0 :I25_1_0" shape="2000.00,2007.20 2003.20,2007.20 2003.20,1996.00 2000.00,1996.00 1999.56,1998.22 1999.00,1999.00 1998.22,1999.56 1997.22,1999.89 1996.00,2000.00 1996.00,2003.20 1998.22,2003.64 1999.00,2004.20 1999.56,2004.98 1999.89,2005.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I26" type="priority" x="2000.00" y="2080.00" incLanes="I25I26_0 H26I26_0" intLanes=":I26_0_0 :I26_2_0" shape="2000.00,2084.00 2003.20,2084.00 2003.20,2072.80 2000.00,2072.80 1999.56,2075.02 1999.00,2075.80 1998.22,2076.36 1997.22,2076.69 1996.00,2076.80 1996.00,2080.00 1998.22,2080.44 1999.00,2081.00 1999.56,2081.78 1999.89,2082.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I27" type="priority" x="2000.00" y="2160.00" incLanes="I26I27_0" intLanes=":I27_0_0 :I27_1_0" shape="2000.00,2167.20 2003.20,2167.20 2003.20,2156.00 2000.00,2156.00 1999.56,2158.22 1999.00,2159.00 1998.22,2159.56 1997.22,2159.89 1996.00,2160.00 1996.00,2163.20 1998.22,2163.64 1999.00,2164.20 1999.56,2164.98 1999.89,2165.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I28" type="priority" x="2000.00" y="2240.00" incLanes="I27I28_0 H28I28_0" intLanes=":I28_0_0 :I28_2_0" shape="2000.00,2244.00 2003.20,2244.00 2003.20,2232.80 2000.00,2232.80 1999.56,2235.02 1999.00,2235.80 1998.22,2236.36 1997.22,2236.69 1996.00,2236.80 1996.00,2240.00 1998.22,2240.44 1999.00,2241.00 1999.56,2241.78 1999.89,2242.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I29" type="priority" x="2000.00" y="2320.00" incLanes="I28I29_0" intLanes=":I29_0_0 :I29_1_0" shape="2000.00,2327.20 2003.20,2327.20 2003.20,2316.00 2000.00,2316.00 1999.56,2318.22 1999.00,2319.00 1998.22,2319.56 1997.22,2319.89 1996.00,2320.00 1996.00,2323.20 1998.22,2323.64 1999.00,2324.20 1999.56,2324.98 1999.89,2325.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I3" type="priority" x="2000.00" y="240.00" incLanes="I2I3_0" intLanes=":I3_0_0 :I3_1_0" shape="2000.00,247.20 2003.20,247.20 2003.20,236.00 2000.00,236.00 1999.56,238.22 1999.00,239.00 1998.22,239.56 1997.22,239.89 1996.00,240.00 1996.00,243.20 1998.22,243.64 1999.00,244.20 1999.56,244.98 1999.89,245.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I30" type="priority" x="2000.00" y="2400.00" incLanes="I29I30_0" intLanes=":I30_0_0" shape="2003.20,2400.00 2000.00,2400.00 2000.00,2403.20 2001.78,2402.84 2002.40,2402.40 2002.84,2401.78 2003.11,2400.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="I4" type="priority" x="2000.00" y="320.00" incLanes="I3I4_0 H4I4_0" intLanes=":I4_0_0 :I4_2_0" shape="2000.00,324.00 2003.20,324.00 2003.20,312.80 2000.00,312.80 1999.56,315.02 1999.00,315.80 1998.22,316.36 1997.22,316.69 1996.00,316.80 1996.00,320.00 1998.22,320.44 1999.00,321.00 1999.56,321.78 1999.89,322.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I5" type="priority" x="2000.00" y="400.00" incLanes="I4I5_0" intLanes=":I5_0_0 :I5_1_0" shape="2000.00,407.20 2003.20,407.20 2003.20,396.00 2000.00,396.00 1999.56,398.22 1999.00,399.00 1998.22,399.56 1997.22,399.89 1996.00,400.00 1996.00,403.20 1998.22,403.64 1999.00,404.20 1999.56,404.98 1999.89,405.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I6" type="priority" x="2000.00" y="480.00" incLanes="I5I6_0 H6I6_0" intLanes=":I6_0_0 :I6_2_0" shape="2000.00,484.00 2003.20,484.00 2003.20,472.80 2000.00,472.80 1999.56,475.02 1999.00,475.80 1998.22,476.36 1997.22,476.69 1996.00,476.80 1996.00,480.00 1998.22,480.44 1999.00,481.00 1999.56,481.78 1999.89,482.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I7" type="priority" x="2000.00" y="560.00" incLanes="I6I7_0" intLanes=":I7_0_0 :I7_1_0" shape="2000.00,567.20 2003.20,567.20 2003.20,556.00 2000.00,556.00 1999.56,558.22 1999.00,559.00 1998.22,559.56 1997.22,559.89 1996.00,560.00 1996.00,563.20 1998.22,563.64 1999.00,564.20 1999.56,564.98 1999.89,565.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I8" type="priority" x="2000.00" y="640.00" incLanes="I7I8_0 H8I8_0" intLanes=":I8_0_0 :I8_2_0" shape="2000.00,644.00 2003.20,644.00 2003.20,632.80 2000.00,632.80 1999.56,635.02 1999.00,635.80 1998.22,636.36 1997.22,636.69 1996.00,636.80 1996.00,640.00 1998.22,640.44 1999.00,641.00 1999.56,641.78 1999.89,642.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="I9" type="priority" x="2000.00" y="720.00" incLanes="I8I9_0" intLanes=":I9_0_0 :I9_1_0" shape="2000.00,727.20 2003.20,727.20 2003.20,716.00 2000.00,716.00 1999.56,718.22 1999.00,719.00 1998.22,719.56 1997.22,719.89 1996.00,720.00 1996.00,723.20 1998.22,723.64 1999.00,724.20 1999.56,724.98 1999.89,725.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":B1_4_0" type="internal" x="250.15" y="80.41" incLanes=":B1_3_0 B2B1_0" intLanes=":B1_1_0"/>
    <junction id=":B10_7_0" type="internal" x="251.55" y="801.05" incLanes=":B10_4_0 A10B10_0" intLanes=":B10_1_0 :B10_2_0 :B10_5_0 :B10_6_0"/>
    <junction id=":B11_4_0" type="internal" x="250.15" y="880.41" incLanes=":B11_3_0 B12B11_0" intLanes=":B11_1_0"/>
    <junction id=":B12_4_0" type="internal" x="249.59" y="960.15" incLanes=":B12_1_0 A12B12_0" intLanes=":B12_3_0"/>
    <junction id=":B13_4_0" type="internal" x="250.15" y="1040.41" incLanes=":B13_3_0 B14B13_0" intLanes=":B13_1_0"/>
    <junction id=":B14_4_0" type="internal" x="249.59" y="1120.15" incLanes=":B14_1_0 A14B14_0" intLanes=":B14_3_0"/>
    <junction id=":B15_4_0" type="internal" x="250.15" y="1200.41" incLanes=":B15_3_0 B16B15_0" intLanes=":B15_1_0"/>
    <junction id=":B16_4_0" type="internal" x="249.59" y="1280.15" incLanes=":B16_1_0 A16B16_0" intLanes=":B16_3_0"/>
    <junction id=":B17_4_0" type="internal" x="250.15" y="1360.41" incLanes=":B17_3_0 B18B17_0" intLanes=":B17_1_0"/>
    <junction id=":B18_4_0" type="internal" x="249.59" y="1440.15" incLanes=":B18_1_0 A18B18_0" intLanes=":B18_3_0"/>
    <junction id=":B19_4_0" type="internal" x="250.15" y="1520.41" incLanes=":B19_3_0 B20B19_0" intLanes=":B19_1_0"/>
    <junction id=":B2_4_0" type="internal" x="249.59" y="160.15" incLanes=":B2_1_0 A2B2_0" intLanes=":B2_3_0"/>
    <junction id=":B20_7_0" type="internal" x="251.55" y="1601.05" incLanes=":B20_4_0 A20B20_0" intLanes=":B20_1_0 :B20_2_0 :B20_5_0 :B20_6_0"/>
    <junction id=":B21_4_0" type="internal" x="250.15" y="1680.41" incLanes=":B21_3_0 B22B21_0" intLanes=":B21_1_0"/>
    <junction id=":B22_4_0" type="internal" x="249.59" y="1760.15" incLanes=":B22_1_0 A22B22_0" intLanes=":B22_3_0"/>
    <junction id=":B23_4_0" type="internal" x="250.15" y="1840.41" incLanes=":B23_3_0 B24B23_0" intLanes=":B23_1_0"/>
    <junction id=":B24_4_0" type="internal" x="249.59" y="1920.15" incLanes=":B24_1_0 A24B24_0" intLanes=":B24_3_0"/>
    <junction id=":B25_4_0" type="internal" x="250.15" y="2000.41" incLanes=":B25_3_0 B26B25_0" intLanes=":B25_1_0"/>
    <junction id=":B26_4_0" type="internal" x="249.59" y="2080.15" incLanes=":B26_1_0 A26B26_0" intLanes=":B26_3_0"/>
    <junction id=":B27_4_0" type="internal" x="250.15" y="2160.41" incLanes=":B27_3_0 B28B27_0" intLanes=":B27_1_0"/>
    <junction id=":B28_4_0" type="internal" x="249.59" y="2240.15" incLanes=":B28_1_0 A28B28_0" intLanes=":B28_3_0"/>
    <junction id=":B29_4_0" type="internal" x="250.15" y="2320.41" incLanes=":B29_3_0 B30B29_0" intLanes=":B29_1_0"/>
    <junction id=":B3_4_0" type="internal" x="250.15" y="240.41" incLanes=":B3_3_0 B4B3_0" intLanes=":B3_1_0"/>
    <junction id=":B30_3_0" type="internal" x="251.55" y="2401.05" incLanes=":B30_0_0 A30B30_0" intLanes=":B30_1_0 :B30_2_0"/>
    <junction id=":B4_4_0" type="internal" x="249.59" y="320.15" incLanes=":B4_1_0 A4B4_0" intLanes=":B4_3_0"/>
    <junction id=":B5_4_0" type="internal" x="250.15" y="400.41" incLanes=":B5_3_0 B6B5_0" intLanes=":B5_1_0"/>
    <junction id=":B6_4_0" type="internal" x="249.59" y="480.15" incLanes=":B6_1_0 A6B6_0" intLanes=":B6_3_0"/>
    <junction id=":B7_4_0" type="internal" x="250.15" y="560.41" incLanes=":B7_3_0 B8B7_0" intLanes=":B7_1_0"/>
    <junction id=":B8_4_0" type="internal" x="249.59" y="640.15" incLanes=":B8_1_0 A8B8_0" intLanes=":B8_3_0"/>
    <junction id=":B9_4_0" type="internal" x="250.15" y="720.41" incLanes=":B9_3_0 B10B9_0" intLanes=":B9_1_0"/>
    <junction id=":C0_4_0" type="internal" x="498.45" y="-1.05" incLanes=":C0_3_0 D0C0_0" intLanes=":C0_0_0 :C0_1_0"/>
    <junction id=":C1_4_0" type="internal" x="500.41" y="79.85" incLanes=":C1_3_0 D1C1_0" intLanes=":C1_1_0"/>
    <junction id=":C10_7_0" type="internal" x="498.45" y="798.95" incLanes=":C10_6_0 D10C10_0" intLanes=":C10_0_0 :C10_1_0 :C10_3_0 :C10_4_0"/>
    <junction id=":C11_4_0" type="internal" x="500.41" y="879.85" incLanes=":C11_3_0 D11C11_0" intLanes=":C11_1_0"/>
    <junction id=":C12_4_0" type="internal" x="499.85" y="959.59" incLanes=":C12_3_0 C11C12_0" intLanes=":C12_1_0"/>
    <junction id=":C13_4_0" type="internal" x="500.41" y="1039.85" incLanes=":C13_3_0 D13C13_0" intLanes=":C13_1_0"/>
    <junction id=":C14_4_0" type="internal" x="499.85" y="1119.59" incLanes=":C14_3_0 C13C14_0" intLanes=":C14_1_0"/>
    <junction id=":C15_4_0" type="internal" x="500.41" y="1199.85" incLanes=":C15_3_0 D15C15_0" intLanes=":C15_1_0"/>
    <junction id=":C16_4_0" type="internal" x="499.85" y="1279.59" incLanes=":C16_3_0 C15C16_0" intLanes=":C16_1_0"/>
    <junction id=":C17_4_0" type="internal" x="500.41" y="1359.85" incLanes=":C17_3_0 D17C17_0" intLanes=":C17_1_0"/>
    <junction id=":C18_4_0" type="internal" x="499.85" y="1439.59" incLanes=":C18_3_0 C17C18_0" intLanes=":C18_1_0"/>
    <junction id=":C19_4_0" type="internal" x="500.41" y="1519.85" incLanes=":C19_3_0 D19C19_0" intLanes=":C19_1_0"/>
    <junction id=":C2_4_0" type="internal" x="499.85" y="159.59" incLanes=":C2_3_0 C1C2_0" intLanes=":C2_1_0"/>
    <junction id=":C20_7_0" type="internal" x="498.45" y="1598.95" incLanes=":C20_6_0 D20C20_0" intLanes=":C20_0_0 :C20_1_0 :C20_3_0 :C20_4_0"/>
    <junction id=":C21_4_0" type="internal" x="500.41" y="1679.85" incLanes=":C21_3_0 D21C21_0" intLanes=":C21_1_0"/>
    <junction id=":C22_4_0" type="internal" x="499.85" y="1759.59" incLanes=":C22_3_0 C21C22_0" intLanes=":C22_1_0"/>
    <junction id=":C23_4_0" type="internal" x="500.41" y="1839.85" incLanes=":C23_3_0 D23C23_0" intLanes=":C23_1_0"/>
    <junction id=":C24_4_0" type="internal" x="499.85" y="1919.59" incLanes=":C24_3_0 C23C24_0" intLanes=":C24_1_0"/>
    <junction id=":C25_4_0" type="internal" x="500.41" y="1999.85" incLanes=":C25_3_0 D25C25_0" intLanes=":C25_1_0"/>
    <junction id=":C26_4_0" type="internal" x="499.85" y="2079.59" incLanes=":C26_3_0 C25C26_0" intLanes=":C26_1_0"/>
    <junction id=":C27_4_0" type="internal" x="500.41" y="2159.85" incLanes=":C27_3_0 D27C27_0" intLanes=":C27_1_0"/>
    <junction id=":C28_4_0" type="internal" x="499.85" y="2239.59" incLanes=":C28_3_0 C27C28_0" intLanes=":C28_1_0"/>
    <junction id=":C29_4_0" type="internal" x="500.41" y="2319.85" incLanes=":C29_3_0 D29C29_0" intLanes=":C29_1_0"/>
    <junction id=":C3_4_0" type="internal" x="500.41" y="239.85" incLanes=":C3_3_0 D3C3_0" intLanes=":C3_1_0"/>
    <junction id=":C4_4_0" type="internal" x="499.85" y="319.59" incLanes=":C4_3_0 C3C4_0" intLanes=":C4_1_0"/>
    <junction id=":C5_4_0" type="internal" x="500.41" y="399.85" incLanes=":C5_3_0 D5C5_0" intLanes=":C5_1_0"/>
    <junction id=":C6_4_0" type="internal" x="499.85" y="479.59" incLanes=":C6_3_0 C5C6_0" intLanes=":C6_1_0"/>
    <junction id=":C7_4_0" type="internal" x="500.41" y="559.85" incLanes=":C7_3_0 D7C7_0" intLanes=":C7_1_0"/>
    <junction id=":C8_4_0" type="internal" x="499.85" y="639.59" incLanes=":C8_3_0 C7C8_0" intLanes=":C8_1_0"/>
    <junction id=":C9_4_0" type="internal" x="500.41" y="719.85" incLanes=":C9_3_0 D9C9_0" intLanes=":C9_1_0"/>
    <junction id=":D1_4_0" type="internal" x="750.15" y="80.41" incLanes=":D1_3_0 D2D1_0" intLanes=":D1_1_0"/>
    <junction id=":D10_7_0" type="internal" x="751.55" y="801.05" incLanes=":D10_4_0 C10D10_0" intLanes=":D10_1_0 :D10_2_0 :D10_5_0 :D10_6_0"/>
    <junction id=":D11_4_0" type="internal" x="750.15" y="880.41" incLanes=":D11_3_0 D12D11_0" intLanes=":D11_1_0"/>
    <junction id=":D12_4_0" type="internal" x="749.59" y="960.15" incLanes=":D12_1_0 C12D12_0" intLanes=":D12_3_0"/>
    <junction id=":D13_4_0" type="internal" x="750.15" y="1040.41" incLanes=":D13_3_0 D14D13_0" intLanes=":D13_1_0"/>
    <junction id=":D14_4_0" type="internal" x="749.59" y="1120.15" incLanes=":D14_1_0 C14D14_0" intLanes=":D14_3_0"/>
    <junction id=":D15_4_0" type="internal" x="750.15" y="1200.41" incLanes=":D15_3_0 D16D15_0" intLanes=":D15_1_0"/>
    <junction id=":D16_4_0" type="internal" x="749.59" y="1280.15" incLanes=":D16_1_0 C16D16_0" intLanes=":D16_3_0"/>
    <junction id=":D17_4_0" type="internal" x="750.15" y="1360.41" incLanes=":D17_3_0 D18D17_0" intLanes=":D17_1_0"/>
    <junction id=":D18_4_0" type="internal" x="749.59" y="1440.15" incLanes=":D18_1_0 C18D18_0" intLanes=":D18_3_0"/>
    <junction id=":D19_4_0" type="internal" x="750.15" y="1520.41" incLanes=":D19_3_0 D20D19_0" intLanes=":D19_1_0"/>
    <junction id=":D2_4_0" type="internal" x="749.59" y="160.15" incLanes=":D2_1_0 C2D2_0" intLanes=":D2_3_0"/>
    <junction id=":D20_7_0" type="internal" x="751.55" y="1601.05" incLanes=":D20_4_0 C20D20_0" intLanes=":D20_1_0 :D20_2_0 :D20_5_0 :D20_6_0"/>
    <junction id=":D21_4_0" type="internal" x="750.15" y="1680.41" incLanes=":D21_3_0 D22D21_0" intLanes=":D21_1_0"/>
    <junction id=":D22_4_0" type="internal" x="749.59" y="1760.15" incLanes=":D22_1_0 C22D22_0" intLanes=":D22_3_0"/>
    <junction id=":D23_4_0" type="internal" x="750.15" y="1840.41" incLanes=":D23_3_0 D24D23_0" intLanes=":D23_1_0"/>
    <junction id=":D24_4_0" type="internal" x="749.59" y="1920.15" incLanes=":D24_1_0 C24D24_0" intLanes=":D24_3_0"/>
    <junction id=":D25_4_0" type="internal" x="750.15" y="2000.41" incLanes=":D25_3_0 D26D25_0" intLanes=":D25_1_0"/>
    <junction id=":D26_4_0" type="internal" x="749.59" y="2080.15" incLanes=":D26_1_0 C26D26_0" intLanes=":D26_3_0"/>
    <junction id=":D27_4_0" type="internal" x="750.15" y="2160.41" incLanes=":D27_3_0 D28D27_0" intLanes=":D27_1_0"/>
    <junction id=":D28_4_0" type="internal" x="749.59" y="2240.15" incLanes=":D28_1_0 C28D28_0" intLanes=":D28_3_0"/>
    <junction id=":D29_4_0" type="internal" x="750.15" y="2320.41" incLanes=":D29_3_0 D30D29_0" intLanes=":D29_1_0"/>
    <junction id=":D3_4_0" type="internal" x="750.15" y="240.41" incLanes=":D3_3_0 D4D3_0" intLanes=":D3_1_0"/>
    <junction id=":D30_4_0" type="internal" x="751.55" y="2401.05" incLanes=":D30_1_0 C30D30_0" intLanes=":D30_2_0 :D30_3_0"/>
    <junction id=":D4_4_0" type="internal" x="749.59" y="320.15" incLanes=":D4_1_0 C4D4_0" intLanes=":D4_3_0"/>
    <junction id=":D5_4_0" type="internal" x="750.15" y="400.41" incLanes=":D5_3_0 D6D5_0" intLanes=":D5_1_0"/>
    <junction id=":D6_4_0" type="internal" x="749.59" y="480.15" incLanes=":D6_1_0 C6D6_0" intLanes=":D6_3_0"/>
    <junction id=":D7_4_0" type="internal" x="750.15" y="560.41" incLanes=":D7_3_0 D8D7_0" intLanes=":D7_1_0"/>
    <junction id=":D8_4_0" type="internal" x="749.59" y="640.15" incLanes=":D8_1_0 C8D8_0" intLanes=":D8_3_0"/>
    <junction id=":D9_4_0" type="internal" x="750.15" y="720.41" incLanes=":D9_3_0 D10D9_0" intLanes=":D9_1_0"/>
    <junction id=":E0_4_0" type="internal" x="998.45" y="-1.05" incLanes=":E0_3_0 F0E0_0" intLanes=":E0_0_0 :E0_1_0"/>
    <junction id=":E1_4_0" type="internal" x="1000.41" y="79.85" incLanes=":E1_3_0 F1E1_0" intLanes=":E1_1_0"/>
    <junction id=":E10_7_0" type="internal" x="998.45" y="798.95" incLanes=":E10_6_0 F10E10_0" intLanes=":E10_0_0 :E10_1_0 :E10_3_0 :E10_4_0"/>
    <junction id=":E11_4_0" type="internal" x="1000.41" y="879.85" incLanes=":E11_3_0 F11E11_0" intLanes=":E11_1_0"/>
    <junction id=":E12_4_0" type="internal" x="999.85" y="959.59" incLanes=":E12_3_0 E11E12_0" intLanes=":E12_1_0"/>
    <junction id=":E13_4_0" type="internal" x="1000.41" y="1039.85" incLanes=":E13_3_0 F13E13_0" intLanes=":E13_1_0"/>
    <junction id=":E14_4_0" type="internal" x="999.85" y="1119.59" incLanes=":E14_3_0 E13E14_0" intLanes=":E14_1_0"/>
    <junction id=":E15_4_0" type="internal" x="1000.41" y="1199.85" incLanes=":E15_3_0 F15E15_0" intLanes=":E15_1_0"/>
    <junction id=":E16_4_0" type="internal" x="999.85" y="1279.59" incLanes=":E16_3_0 E15E16_0" intLanes=":E16_1_0"/>
    <junction id=":E17_4_0" type="internal" x="1000.41" y="1359.85" incLanes=":E17_3_0 F17E17_0" intLanes=":E17_1_0"/>
    <junction id=":E18_4_0" type="internal" x="999.85" y="1439.59" incLanes=":E18_3_0 E17E18_0" intLanes=":E18_1_0"/>
    <junction id=":E19_4_0" type="internal" x="1000.41" y="1519.85" incLanes=":E19_3_0 F19E19_0" intLanes=":E19_1_0"/>
    <junction id=":E2_4_0" type="internal" x="999.85" y="159.59" incLanes=":E2_3_0 E1E2_0" intLanes=":E2_1_0"/>
    <junction id=":E20_7_0" type="internal" x="998.45" y="1598.95" incLanes=":E20_6_0 F20E20_0" intLanes=":E20_0_0 :E20_1_0 :E20_3_0 :E20_4_0"/>
    <junction id=":E21_4_0" type="internal" x="1000.41" y="1679.85" incLanes=":E21_3_0 F21E21_0" intLanes=":E21_1_0"/>
    <junction id=":E22_4_0" type="internal" x="999.85" y="1759.59" incLanes=":E22_3_0 E21E22_0" intLanes=":E22_1_0"/>
    <junction id=":E23_4_0" type="internal" x="1000.41" y="1839.85" incLanes=":E23_3_0 F23E23_0" intLanes=":E23_1_0"/>
    <junction id=":E24_4_0" type="internal" x="999.85" y="1919.59" incLanes=":E24_3_0 E23E24_0" intLanes=":E24_1_0"/>
    <junction id=":E25_4_0" type="internal" x="1000.41" y="1999.85" incLanes=":E25_3_0 F25E25_0" intLanes=":E25_1_0"/>
    <junction id=":E26_4_0" type="internal" x="999.85" y="2079.59" incLanes=":E26_3_0 E25E26_0" intLanes=":E26_1_0"/>
    <junction id=":E27_4_0" type="internal" x="1000.41" y="2159.85" incLanes=":E27_3_0 F27E27_0" intLanes=":E27_1_0"/>
    <junction id=":E28_4_0" type="internal" x="999.85" y="2239.59" incLanes=":E28_3_0 E27E28_0" intLanes=":E28_1_0"/>
    <junction id=":E29_4_0" type="internal" x="1000.41" y="2319.85" incLanes=":E29_3_0 F29E29_0" intLanes=":E29_1_0"/>
    <junction id=":E3_4_0" type="internal" x="1000.41" y="239.85" incLanes=":E3_3_0 F3E3_0" intLanes=":E3_1_0"/>
    <junction id=":E4_4_0" type="internal" x="999.85" y="319.59" incLanes=":E4_3_0 E3E4_0" intLanes=":E4_1_0"/>
    <junction id=":E5_4_0" type="internal" x="1000.41" y="399.85" incLanes=":E5_3_0 F5E5_0" intLanes=":E5_1_0"/>
    <junction id=":E6_4_0" type="internal" x="999.85" y="479.59" incLanes=":E6_3_0 E5E6_0" intLanes=":E6_1_0"/>
    <junction id=":E7_4_0" type="internal" x="1000.41" y="559.85" incLanes=":E7_3_0 F7E7_0" intLanes=":E7_1_0"/>
    <junction id=":E8_4_0" type="internal" x="999.85" y="639.59" incLanes=":E8_3_0 E7E8_0" intLanes=":E8_1_0"/>
    <junction id=":E9_4_0" type="internal" x="1000.41" y="719.85" incLanes=":E9_3_0 F9E9_0" intLanes=":E9_1_0"/>
    <junction id=":F1_4_0" type="internal" x="1250.15" y="80.41" incLanes=":F1_3_0 F2F1_0" intLanes=":F1_1_0"/>
    <junction id=":F10_7_0" type="internal" x="1251.55" y="801.05" incLanes=":F10_4_0 E10F10_0" intLanes=":F10_1_0 :F10_2_0 :F10_5_0 :F10_6_0"/>
    <junction id=":F11_4_0" type="internal" x="1250.15" y="880.41" incLanes=":F11_3_0 F12F11_0" intLanes=":F11_1_0"/>
    <junction id=":F12_4_0" type="internal" x="1249.59" y="960.15" incLanes=":F12_1_0 E12F12_0" intLanes=":F12_3_0"/>
    <junction id=":F13_4_0" type="internal" x="1250.15" y="1040.41" incLanes=":F13_3_0 F14F13_0" intLanes=":F13_1_0"/>
    <junction id=":F14_4_0" type="internal" x="1249.59" y="1120.15" incLanes=":F14_1_0 E14F14_0" intLanes=":F14_3_0"/>
    <junction id=":F15_4_0" type="internal" x="1250.15" y="1200.41" incLanes=":F15_3_0 F16F15_0" intLanes=":F15_1_0"/>
    <junction id=":F16_4_0" type="internal" x="1249.59" y="1280.15" incLanes=":F16_1_0 E16F16_0" intLanes=":F16_3_0"/>
    <junction id=":F17_4_0" type="internal" x="1250.15" y="1360.41" incLanes=":F17_3_0 F18F17_0" intLanes=":F17_1_0"/>
    <junction id=":F18_4_0" type="internal" x="1249.59" y="1440.15" incLanes=":F18_1_0 E18F18_0" intLanes=":F18_3_0"/>
    <junction id=":F19_4_0" type="internal" x="1250.15" y="1520.41" incLanes=":F19_3_0 F20F19_0" intLanes=":F19_1_0"/>
    <junction id=":F2_4_0" type="internal" x="1249.59" y="160.15" incLanes=":F2_1_0 E2F2_0" intLanes=":F2_3_0"/>
    <junction id=":F20_7_0" type="internal" x="1251.55" y="1601.05" incLanes=":F20_4_0 E20F20_0" intLanes=":F20_1_0 :F20_2_0 :F20_5_0 :F20_6_0"/>
    <junction id=":F21_4_0" type="internal" x="1250.15" y="1680.41" incLanes=":F21_3_0 F22F21_0" intLanes=":F21_1_0"/>
    <junction id=":F22_4_0" type="internal" x="1249.59" y="1760.15" incLanes=":F22_1_0 E22F22_0" intLanes=":F22_3_0"/>
    <junction id=":F23_4_0" type="internal" x="1250.15" y="1840.41" incLanes=":F23_3_0 F24F23_0" intLanes=":F23_1_0"/>
    <junction id=":F24_4_0" type="internal" x="1249.59" y="1920.15" incLanes=":F24_1_0 E24F24_0" intLanes=":F24_3_0"/>
    <junction id=":F25_4_0" type="internal" x="1250.15" y="2000.41" incLanes=":F25_3_0 F26F25_0" intLanes=":F25_1_0"/>
    <junction id=":F26_4_0" type="internal" x="1249.59" y="2080.15" incLanes=":F26_1_0 E26F26_0" intLanes=":F26_3_0"/>
    <junction id=":F27_4_0" type="internal" x="1250.15" y="2160.41" incLanes=":F27_3_0 F28F27_0" intLanes=":F27_1_0"/>
    <junction id=":F28_4_0" type="internal" x="1249.59" y="2240.15" incLanes=":F28_1_0 E28F28_0" intLanes=":F28_3_0"/>
    <junction id=":F29_4_0" type="internal" x="1250.15" y="2320.41" incLanes=":F29_3_0 F30F29_0" intLanes=":F29_1_0"/>
    <junction id=":F3_4_0" type="internal" x="1250.15" y="240.41" incLanes=":F3_3_0 F4F3_0" intLanes=":F3_1_0"/>
    <junction id=":F30_4_0" type="internal" x="1251.55" y="2401.05" incLanes=":F30_1_0 E30F30_0" intLanes=":F30_2_0 :F30_3_0"/>
    <junction id=":F4_4_0" type="internal" x="1249.59" y="320.15" incLanes=":F4_1_0 E4F4_0" intLanes=":F4_3_0"/>
    <junction id=":F5_4_0" type="internal" x="1250.15" y="400.41" incLanes=":F5_3_0 F6F5_0" intLanes=":F5_1_0"/>
    <junction id=":F6_4_0" type="internal" x="1249.59" y="480.15" incLanes=":F6_1_0 E6F6_0" intLanes=":F6_3_0"/>
    <junction id=":F7_4_0" type="internal" x="1250.15" y="560.41" incLanes=":F7_3_0 F8F7_0" intLanes=":F7_1_0"/>
    <junction id=":F8_4_0" type="internal" x="1249.59" y="640.15" incLanes=":F8_1_0 E8F8_0" intLanes=":F8_3_0"/>
    <junction id=":F9_4_0" type="internal" x="1250.15" y="720.41" incLanes=":F9_3_0 F10F9_0" intLanes=":F9_1_0"/>
    <junction id=":G0_4_0" type="internal" x="1498.45" y="-1.05" incLanes=":G0_3_0 H0G0_0" intLanes=":G0_0_0 :G0_1_0"/>
    <junction id=":G1_4_0" type="internal" x="1500.41" y="79.85" incLanes=":G1_3_0 H1G1_0" intLanes=":G1_1_0"/>
    <junction id=":G10_7_0" type="internal" x="1498.45" y="798.95" incLanes=":G10_6_0 H10G10_0" intLanes=":G10_0_0 :G10_1_0 :G10_3_0 :G10_4_0"/>
    <junction id=":G11_4_0" type="internal" x="1500.41" y="879.85" incLanes=":G11_3_0 H11G11_0" intLanes=":G11_1_0"/>
    <junction id=":G12_4_0" type="internal" x="1499.85" y="959.59" incLanes=":G12_3_0 G11G12_0" intLanes=":G12_1_0"/>
    <junction id=":G13_4_0" type="internal" x="1500.41" y="1039.85" incLanes=":G13_3_0 H13G13_0" intLanes=":G13_1_0"/>
    <junction id=":G14_4_0" type="internal" x="1499.85" y="1119.59" incLanes=":G14_3_0 G13G14_0" intLanes=":G14_1_0"/>
    <junction id=":G15_4_0" type="internal" x="1500.41" y="1199.85" incLanes=":G15_3_0 H15G15_0" intLanes=":G15_1_0"/>
    <junction id=":G16_4_0" type="internal" x="1499.85" y="1279.59" incLanes=":G16_3_0 G15G16_0" intLanes=":G16_1_0"/>
    <junction id=":G17_4_0" type="internal" x="1500.41" y="1359.85" incLanes=":G17_3_0 H17G17_0" intLanes=":G17_1_0"/>
    <junction id=":G18_4_0" type="internal" x="1499.85" y="1439.59" incLanes=":G18_3_0 G17G18_0" intLanes=":G18_1_0"/>
    <junction id=":G19_4_0" type="internal" x="1500.41" y="1519.85" incLanes=":G19_3_0 H19G19_0" intLanes=":G19_1_0"/>
    <junction id=":G2_4_0" type="internal" x="1499.85" y="159.59" incLanes=":G2_3_0 G1G2_0" intLanes=":G2_1_0"/>
    <junction id=":G20_7_0" type="internal" x="1498.45" y="1598.95" incLanes=":G20_6_0 H20G20_0" intLanes=":G20_0_0 :G20_1_0 :G20_3_0 :G20_4_0"/>
    <junction id=":G21_4_0" type="internal" x="1500.41" y="1679.85" incLanes=":G21_3_0 H21G21_0" intLanes=":G21_1_0"/>
    <junction id=":G22_4_0" type="internal" x="1499.85" y="1759.59" incLanes=":G22_3_0 G21G22_0" intLanes=":G22_1_0"/>
    <junction id=":G23_4_0" type="internal" x="1500.41" y="1839.85" incLanes=":G23_3_0 H23G23_0" intLanes=":G23_1_0"/>
    <junction id=":G24_4_0" type="internal" x="1499.85" y="1919.59" incLanes=":G24_3_0 G23G24_0" intLanes=":G24_1_0"/>
    <junction id=":G25_4_0" type="internal" x="1500.41" y="1999.85" incLanes=":G25_3_0 H25G25_0" intLanes=":G25_1_0"/>
    <junction id=":G26_4_0" type="internal" x="1499.85" y="2079.59" incLanes=":G26_3_0 G25G26_0" intLanes=":G26_1_0"/>
    <junction id=":G27_4_0" type="internal" x="1500.41" y="2159.85" incLanes=":G27_3_0 H27G27_0" intLanes=":G27_1_0"/>
    <junction id=":G28_4_0" type="internal" x="1499.85" y="2239.59" incLanes=":G28_3_0 G27G28_0" intLanes=":G28_1_0"/>
    <junction id=":G29_4_0" type="internal" x="1500.41" y="2319.85" incLanes=":G29_3_0 H29G29_0" intLanes=":G29_1_0"/>
    <junction id=":G3_4_0" type="internal" x="1500.41" y="239.85" incLanes=":G3_3_0 H3G3_0" intLanes=":G3_1_0"/>
    <junction id=":G4_4_0" type="internal" x="1499.85" y="319.59" incLanes=":G4_3_0 G3G4_0" intLanes=":G4_1_0"/>
    <junction id=":G5_4_0" type="internal" x="1500.41" y="399.85" incLanes=":G5_3_0 H5G5_0" intLanes=":G5_1_0"/>
    <junction id=":G6_4_0" type="internal" x="1499.85" y="479.59" incLanes=":G6_3_0 G5G6_0" intLanes=":G6_1_0"/>
    <junction id=":G7_4_0" type="internal" x="1500.41" y="559.85" incLanes=":G7_3_0 H7G7_0" intLanes=":G7_1_0"/>
    <junction id=":G8_4_0" type="internal" x="1499.85" y="639.59" incLanes=":G8_3_0 G7G8_0" intLanes=":G8_1_0"/>
    <junction id=":G9_4_0" type="internal" x="1500.41" y="719.85" incLanes=":G9_3_0 H9G9_0" intLanes=":G9_1_0"/>
    <junction id=":H0_3_0" type="internal" x="1750.22" y="0.20" incLanes=":H0_1_0 G0H0_0" intLanes=":H0_2_0"/>
    <junction id=":H1_4_0" type="internal" x="1750.15" y="80.41" incLanes=":H1_3_0 H2H1_0" intLanes=":H1_1_0"/>
    <junction id=":H10_7_0" type="internal" x="1751.55" y="801.05" incLanes=":H10_4_0 G10H10_0" intLanes=":H10_1_0 :H10_2_0 :H10_5_0 :H10_6_0"/>
    <junction id=":H11_4_0" type="internal" x="1750.15" y="880.41" incLanes=":H11_3_0 H12H11_0" intLanes=":H11_1_0"/>
    <junction id=":H12_4_0" type="internal" x="1749.59" y="960.15" incLanes=":H12_1_0 G12H12_0" intLanes=":H12_3_0"/>
    <junction id=":H13_4_0" type="internal" x="1750.15" y="1040.41" incLanes=":H13_3_0 H14H13_0" intLanes=":H13_1_0"/>
    <junction id=":H14_4_0" type="internal" x="1749.59" y="1120.15" incLanes=":H14_1_0 G14H14_0" intLanes=":H14_3_0"/>
    <junction id=":H15_4_0" type="internal" x="1750.15" y="1200.41" incLanes=":H15_3_0 H16H15_0" intLanes=":H15_1_0"/>
    <junction id=":H16_4_0" type="internal" x="1749.59" y="1280.15" incLanes=":H16_1_0 G16H16_0" intLanes=":H16_3_0"/>
    <junction id=":H17_4_0" type="internal" x="1750.15" y="1360.41" incLanes=":H17_3_0 H18H17_0" intLanes=":H17_1_0"/>
    <junction id=":H18_4_0" type="internal" x="1749.59" y="1440.15" incLanes=":H18_1_0 G18H18_0" intLanes=":H18_3_0"/>
    <junction id=":H19_4_0" type="internal" x="1750.15" y="1520.41" incLanes=":H19_3_0 H20H19_0" intLanes=":H19_1_0"/>
    <junction id=":H2_4_0" type="internal" x="1749.59" y="160.15" incLanes=":H2_1_0 G2H2_0" intLanes=":H2_3_0"/>
    <junction id=":H20_7_0" type="internal" x="1751.55" y="1601.05" incLanes=":H20_4_0 G20H20_0" intLanes=":H20_1_0 :H20_2_0 :H20_5_0 :H20_6_0"/>
    <junction id=":H21_4_0" type="internal" x="1750.15" y="1680.41" incLanes=":H21_3_0 H22H21_0" intLanes=":H21_1_0"/>
    <junction id=":H22_4_0" type="internal" x="1749.59" y="1760.15" incLanes=":H22_1_0 G22H22_0" intLanes=":H22_3_0"/>
    <junction id=":H23_4_0" type="internal" x="1750.15" y="1840.41" incLanes=":H23_3_0 H24H23_0" intLanes=":H23_1_0"/>
    <junction id=":H24_4_0" type="internal" x="1749.59" y="1920.15" incLanes=":H24_1_0 G24H24_0" intLanes=":H24_3_0"/>
    <junction id=":H25_4_0" type="internal" x="1750.15" y="2000.41" incLanes=":H25_3_0 H26H25_0" intLanes=":H25_1_0"/>
    <junction id=":H26_4_0" type="internal" x="1749.59" y="2080.15" incLanes=":H26_1_0 G26H26_0" intLanes=":H26_3_0"/>
    <junction id=":H27_4_0" type="internal" x="1750.15" y="2160.41" incLanes=":H27_3_0 H28H27_0" intLanes=":H27_1_0"/>
    <junction id=":H28_4_0" type="internal" x="1749.59" y="2240.15" incLanes=":H28_1_0 G28H28_0" intLanes=":H28_3_0"/>
    <junction id=":H29_4_0" type="internal" x="1750.15" y="2320.41" incLanes=":H29_3_0 H30H29_0" intLanes=":H29_1_0"/>
    <junction id=":H3_4_0" type="internal" x="1750.15" y="240.41" incLanes=":H3_3_0 H4H3_0" intLanes=":H3_1_0"/>
    <junction id=":H30_3_0" type="internal" x="1748.89" y="2397.02" incLanes=":H30_1_0 G30H30_0" intLanes=":H30_2_0"/>
    <junction id=":H4_4_0" type="internal" x="1749.59" y="320.15" incLanes=":H4_1_0 G4H4_0" intLanes=":H4_3_0"/>
    <junction id=":H5_4_0" type="internal" x="1750.15" y="400.41" incLanes=":H5_3_0 H6H5_0" intLanes=":H5_1_0"/>
    <junction id=":H6_4_0" type="internal" x="1749.59" y="480.15" incLanes=":H6_1_0 G6H6_0" intLanes=":H6_3_0"/>
    <junction id=":H7_4_0" type="internal" x="1750.15" y="560.41" incLanes=":H7_3_0 H8H7_0" intLanes=":H7_1_0"/>
    <junction id=":H8_4_0" type="internal" x="1749.59" y="640.15" incLanes=":H8_1_0 G8H8_0" intLanes=":H8_3_0"/>
    <junction id=":H9_4_0" type="internal" x="1750.15" y="720.41" incLanes=":H9_3_0 H10H9_0" intLanes=":H9_1_0"/>
    <junction id=":I10_3_0" type="internal" x="1999.41" y="798.67" incLanes=":I10_2_0 I9I10_0" intLanes=":I10_0_0 :I10_1_0"/>
    <junction id=":I12_2_0" type="internal" x="1999.85" y="959.59" incLanes=":I12_1_0 I11I12_0" intLanes=":I12_0_0"/>
    <junction id=":I14_2_0" type="internal" x="1999.85" y="1119.59" incLanes=":I14_1_0 I13I14_0" intLanes=":I14_0_0"/>
    <junction id=":I16_2_0" type="internal" x="1999.85" y="1279.59" incLanes=":I16_1_0 I15I16_0" intLanes=":I16_0_0"/>
    <junction id=":I18_2_0" type="internal" x="1999.85" y="1439.59" incLanes=":I18_1_0 I17I18_0" intLanes=":I18_0_0"/>
    <junction id=":I2_2_0" type="internal" x="1999.85" y="159.59" incLanes=":I2_1_0 I1I2_0" intLanes=":I2_0_0"/>
    <junction id=":I20_3_0" type="internal" x="1999.41" y="1598.67" incLanes=":I20_2_0 I19I20_0" intLanes=":I20_0_0 :I20_1_0"/>
    <junction id=":I22_2_0" type="internal" x="1999.85" y="1759.59" incLanes=":I22_1_0 I21I22_0" intLanes=":I22_0_0"/>
    <junction id=":I24_2_0" type="internal" x="1999.85" y="1919.59" incLanes=":I24_1_0 I23I24_0" intLanes=":I24_0_0"/>
    <junction id=":I26_2_0" type="internal" x="1999.85" y="2079.59" incLanes=":I26_1_0 I25I26_0" intLanes=":I26_0_0"/>
    <junction id=":I28_2_0" type="internal" x="1999.85" y="2239.59" incLanes=":I28_1_0 I27I28_0" intLanes=":I28_0_0"/>
    <junction id=":I4_2_0" type="internal" x="1999.85" y="319.59" incLanes=":I4_1_0 I3I4_0" intLanes=":I4_0_0"/>
    <junction id=":I6_2_0" type="internal" x="1999.85" y="479.59" incLanes=":I6_1_0 I5I6_0" intLanes=":I6_0_0"/>
    <junction id=":I8_2_0" type="internal" x="1999.85" y="639.59" incLanes=":I8_1_0 I7I8_0" intLanes=":I8_0_0"/>

    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="m"/>
    <connection from="A10A11" to="A11A12" fromLane="0" toLane="0" via=":A11_1_0" dir="s" state="m"/>
    <connection from="A10B10" to="B10B9" fromLane="0" toLane="0" via=":B10_5_0" dir="r" state="M"/>
    <connection from="A10B10" to="B10C10" fromLane="0" toLane="0" via=":B10_6_0" dir="s" state="M"/>
    <connection from="A11A12" to="A12B12" fromLane="0" toLane="0" via=":A12_0_0" dir="r" state="M"/>
    <connection from="A11A12" to="A12A13" fromLane="0" toLane="0" via=":A12_1_0" dir="s" state="M"/>
    <connection from="A12A13" to="A13A14" fromLane="0" toLane="0" via=":A13_1_0" dir="s" state="m"/>
    <connection from="A12B12" to="B12B11" fromLane="0" toLane="0" via=":B12_2_0" dir="r" state="M"/>
    <connection from="A12B12" to="B12C12" fromLane="0" toLane="0" via=":B12_3_0" dir="s" state="M"/>
    <connection from="A13A14" to="A14B14" fromLane="0" toLane="0" via=":A14_0_0" dir="r" state="M"/>
    <connection from="A13A14" to="A14A15" fromLane="0" toLane="0" via=":A14_1_0" dir="s" state="M"/>
    <connection from="A14A15" to="A15A16" fromLane="0" toLane="0" via=":A15_1_0" dir="s" state="m"/>
    <connection from="A14B14" to="B14B13" fromLane="0" toLane="0" via=":B14_2_0" dir="r" state="M"/>
    <connection from="A14B14" to="B14C14" fromLane="0" toLane="0" via=":B14_3_0" dir="s" state="M"/>
    <connection from="A15A16" to="A16B16" fromLane="0" toLane="0" via=":A16_0_0" dir="r" state="M"/>
    <connection from="A15A16" to="A16A17" fromLane="0" toLane="0" via=":A16_1_0" dir="s" state="M"/>
    <connection from="A16A17" to="A17A18" fromLane="0" toLane="0" via=":A17_1_0" dir="s" state="m"/>
    <connection from="A16B16" to="B16B15" fromLane="0" toLane="0" via=":B16_2_0" dir="r" state="M"/>
    <connection from="A16B16" to="B16C16" fromLane="0" toLane="0" via=":B16_3_0" dir="s" state="M"/>
    <connection from="A17A18" to="A18B18" fromLane="0" toLane="0" via=":A18_0_0" dir="r" state="M"/>
    <connection from="A17A18" to="A18A19" fromLane="0" toLane="0" via=":A18_1_0" dir="s" state="M"/>
    <connection from="A18A19" to="A19A20" fromLane="0" toLane="0" via=":A19_1_0" dir="s" state="m"/>
    <connection from="A18B18" to="B18B17" fromLane="0" toLane="0" via=":B18_2_0" dir="r" state="M"/>
    <connection from="A18B18" to="B18C18" fromLane="0" toLane="0" via=":B18_3_0" dir="s" state="M"/>
    <connection from="A19A20" to="A20B20" fromLane="0" toLane="0" via=":A20_1_0" dir="r" state="M"/>
    <connection from="A19A20" to="A20A21" fromLane="0" toLane="0" via=":A20_2_0" dir="s" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_0_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_1_0" dir="s" state="M"/>
    <connection from="A20A21" to="A21A22" fromLane="0" toLane="0" via=":A21_1_0" dir="s" state="m"/>
    <connection from="A20B20" to="B20B19" fromLane="0" toLane="0" via=":B20_5_0" dir="r" state="M"/>
    <connection from="A20B20" to="B20C20" fromLane="0" toLane="0" via=":B20_6_0" dir="s" state="M"/>
    <connection from="A21A22" to="A22B22" fromLane="0" toLane="0" via=":A22_0_0" dir="r" state="M"/>
    <connection from="A21A22" to="A22A23" fromLane="0" toLane="0" via=":A22_1_0" dir="s" state="M"/>
    <connection from="A22A23" to="A23A24" fromLane="0" toLane="0" via=":A23_1_0" dir="s" state="m"/>
    <connection from="A22B22" to="B22B21" fromLane="0" toLane="0" via=":B22_2_0" dir="r" state="M"/>
    <connection from="A22B22" to="B22C22" fromLane="0" toLane="0" via=":B22_3_0" dir="s" state="M"/>
    <connection from="A23A24" to="A24B24" fromLane="0" toLane="0" via=":A24_0_0" dir="r" state="M"/>
    <connection from="A23A24" to="A24A25" fromLane="0" toLane="0" via=":A24_1_0" dir="s" state="M"/>
    <connection from="A24A25" to="A25A26" fromLane="0" toLane="0" via=":A25_1_0" dir="s" state="m"/>
    <connection from="A24B24" to="B24B23" fromLane="0" toLane="0" via=":B24_2_0" dir="r" state="M"/>
    <connection from="A24B24" to="B24C24" fromLane="0" toLane="0" via=":B24_3_0" dir="s" state="M"/>
    <connection from="A25A26" to="A26B26" fromLane="0" toLane="0" via=":A26_0_0" dir="r" state="M"/>
    <connection from="A25A26" to="A26A27" fromLane="0" toLane="0" via=":A26_1_0" dir="s" state="M"/>
    <connection from="A26A27" to="A27A28" fromLane="0" toLane="0" via=":A27_1_0" dir="s" state="m"/>
    <connection from="A26B26" to="B26B25" fromLane="0" toLane="0" via=":B26_2_0" dir="r" state="M"/>
    <connection from="A26B26" to="B26C26" fromLane="0" toLane="0" via=":B26_3_0" dir="s" state="M"/>
    <connection from="A27A28" to="A28B28" fromLane="0" toLane="0" via=":A28_0_0" dir="r" state="M"/>
    <connection from="A27A28" to="A28A29" fromLane="0" toLane="0" via=":A28_1_0" dir="s" state="M"/>
    <connection from="A28A29" to="A29A30" fromLane="0" toLane="0" via=":A29_1_0" dir="s" state="m"/>
    <connection from="A28B28" to="B28B27" fromLane="0" toLane="0" via=":B28_2_0" dir="r" state="M"/>
    <connection from="A28B28" to="B28C28" fromLane="0" toLane="0" via=":B28_3_0" dir="s" state="M"/>
    <connection from="A29A30" to="A30B30" fromLane="0" toLane="0" via=":A30_0_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_1_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="s" state="M"/>
    <connection from="A30B30" to="B30B29" fromLane="0" toLane="0" via=":B30_1_0" dir="r" state="M"/>
    <connection from="A30B30" to="B30C30" fromLane="0" toLane="0" via=":B30_2_0" dir="s" state="M"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_0_0" dir="r" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_1_0" dir="s" state="M"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_1_0" dir="s" state="m"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="M"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_3_0" dir="s" state="M"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_0_0" dir="r" state="M"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_1_0" dir="s" state="M"/>
    <connection from="A6A7" to="A7A8" fromLane="0" toLane="0" via=":A7_1_0" dir="s" state="m"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_2_0" dir="r" state="M"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_3_0" dir="s" state="M"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="0" via=":A8_0_0" dir="r" state="M"/>
    <connection from="A7A8" to="A8A9" fromLane="0" toLane="0" via=":A8_1_0" dir="s" state="M"/>
    <connection from="A8A9" to="A9A10" fromLane="0" toLane="0" via=":A9_1_0" dir="s" state="m"/>
    <connection from="A8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_2_0" dir="r" state="M"/>
    <connection from="A8B8" to="B8C8" fromLane="0" toLane="0" via=":B8_3_0" dir="s" state="M"/>
    <connection from="A9A10" to="A10B10" fromLane="0" toLane="0" via=":A10_1_0" dir="r" state="M"/>
    <connection from="A9A10" to="A10A11" fromLane="0" toLane="0" via=":A10_2_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_2_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" dir="l" state="m"/>
    <connection from="B10A10" to="A10A11" fromLane="0" toLane="0" via=":A10_0_0" dir="r" state="M"/>
    <connection from="B10B9" to="B9A9" fromLane="0" toLane="0" via=":B9_0_0" dir="r" state="M"/>
    <connection from="B10B9" to="B9B8" fromLane="0" toLane="0" via=":B9_1_0" dir="s" state="M"/>
    <connection from="B10C10" to="C10D10" fromLane="0" toLane="0" via=":C10_5_0" dir="s" state="M"/>
    <connection from="B10C10" to="C10C11" fromLane="0" toLane="0" via=":C10_6_0" dir="l" state="m"/>
    <connection from="B11A11" to="A11A12" fromLane="0" toLane="0" via=":A11_0_0" dir="r" state="M"/>
    <connection from="B11B10" to="B10A10" fromLane="0" toLane="0" via=":B10_0_0" dir="r" state="m"/>
    <connection from="B11B10" to="B10B9" fromLane="0" toLane="0" via=":B10_1_0" dir="s" state="m"/>
    <connection from="B11B10" to="B10C10" fromLane="0" toLane="0" via=":B10_2_0" dir="l" state="m"/>
    <connection from="B12B11" to="B11A11" fromLane="0" toLane="0" via=":B11_0_0" dir="r" state="M"/>
    <connection from="B12B11" to="B11B10" fromLane="0" toLane="0" via=":B11_1_0" dir="s" state="M"/>
    <connection from="B12C12" to="C12D12" fromLane="0" toLane="0" via=":C12_2_0" dir="s" state="m"/>
    <connection from="B12C12" to="C12C13" fromLane="0" toLane="0" via=":C12_3_0" dir="l" state="m"/>
    <connection from="B13A13" to="A13A14" fromLane="0" toLane="0" via=":A13_0_0" dir="r" state="M"/>
    <connection from="B13B12" to="B12B11" fromLane="0" toLane="0" via=":B12_0_0" dir="s" state="m"/>
    <connection from="B13B12" to="B12C12" fromLane="0" toLane="0" via=":B12_1_0" dir="l" state="m"/>
    <connection from="B14B13" to="B13A13" fromLane="0" toLane="0" via=":B13_0_0" dir="r" state="M"/>
    <connection from="B14B13" to="B13B12" fromLane="0" toLane="0" via=":B13_1_0" dir="s" state="M"/>
    <connection from="B14C14" to="C14D14" fromLane="0" toLane="0" via=":C14_2_0" dir="s" state="m"/>
    <connection from="B14C14" to="C14C15" fromLane="0" toLane="0" via=":C14_3_0" dir="l" state="m"/>
    <connection from="B15A15" to="A15A16" fromLane="0" toLane="0" via=":A15_0_0" dir="r" state="M"/>
    <connection from="B15B14" to="B14B13" fromLane="0" toLane="0" via=":B14_0_0" dir="s" state="m"/>
    <connection from="B15B14" to="B14C14" fromLane="0" toLane="0" via=":B14_1_0" dir="l" state="m"/>
    <connection from="B16B15" to="B15A15" fromLane="0" toLane="0" via=":B15_0_0" dir="r" state="M"/>
    <connection from="B16B15" to="B15B14" fromLane="0" toLane="0" via=":B15_1_0" dir="s" state="M"/>
    <connection from="B16C16" to="C16D16" fromLane="0" toLane="0" via=":C16_2_0" dir="s" state="m"/>
    <connection from="B16C16" to="C16C17" fromLane="0" toLane="0" via=":C16_3_0" dir="l" state="m"/>
    <connection from="B17A17" to="A17A18" fromLane="0" toLane="0" via=":A17_0_0" dir="r" state="M"/>
    <connection from="B17B16" to="B16B15" fromLane="0" toLane="0" via=":B16_0_0" dir="s" state="m"/>
    <connection from="B17B16" to="B16C16" fromLane="0" toLane="0" via=":B16_1_0" dir="l" state="m"/>
    <connection from="B18B17" to="B17A17" fromLane="0" toLane="0" via=":B17_0_0" dir="r" state="M"/>
    <connection from="B18B17" to="B17B16" fromLane="0" toLane="0" via=":B17_1_0" dir="s" state="M"/>
    <connection from="B18C18" to="C18D18" fromLane="0" toLane="0" via=":C18_2_0" dir="s" state="m"/>
    <connection from="B18C18" to="C18C19" fromLane="0" toLane="0" via=":C18_3_0" dir="l" state="m"/>
    <connection from="B19A19" to="A19A20" fromLane="0" toLane="0" via=":A19_0_0" dir="r" state="M"/>
    <connection from="B19B18" to="B18B17" fromLane="0" toLane="0" via=":B18_0_0" dir="s" state="m"/>
    <connection from="B19B18" to="B18C18" fromLane="0" toLane="0" via=":B18_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="M"/>
    <connection from="B20A20" to="A20A21" fromLane="0" toLane="0" via=":A20_0_0" dir="r" state="M"/>
    <connection from="B20B19" to="B19A19" fromLane="0" toLane="0" via=":B19_0_0" dir="r" state="M"/>
    <connection from="B20B19" to="B19B18" fromLane="0" toLane="0" via=":B19_1_0" dir="s" state="M"/>
    <connection from="B20C20" to="C20D20" fromLane="0" toLane="0" via=":C20_5_0" dir="s" state="M"/>
    <connection from="B20C20" to="C20C21" fromLane="0" toLane="0" via=":C20_6_0" dir="l" state="m"/>
    <connection from="B21A21" to="A21A22" fromLane="0" toLane="0" via=":A21_0_0" dir="r" state="M"/>
    <connection from="B21B20" to="B20A20" fromLane="0" toLane="0" via=":B20_0_0" dir="r" state="m"/>
    <connection from="B21B20" to="B20B19" fromLane="0" toLane="0" via=":B20_1_0" dir="s" state="m"/>
    <connection from="B21B20" to="B20C20" fromLane="0" toLane="0" via=":B20_2_0" dir="l" state="m"/>
    <connection from="B22B21" to="B21A21" fromLane="0" toLane="0" via=":B21_0_0" dir="r" state="M"/>
    <connection from="B22B21" to="B21B20" fromLane="0" toLane="0" via=":B21_1_0" dir="s" state="M"/>
    <connection from="B22C22" to="C22D22" fromLane="0" toLane="0" via=":C22_2_0" dir="s" state="m"/>
    <connection from="B22C22" to="C22C23" fromLane="0" toLane="0" via=":C22_3_0" dir="l" state="m"/>
    <connection from="B23A23" to="A23A24" fromLane="0" toLane="0" via=":A23_0_0" dir="r" state="M"/>
    <connection from="B23B22" to="B22B21" fromLane="0" toLane="0" via=":B22_0_0" dir="s" state="m"/>
    <connection from="B23B22" to="B22C22" fromLane="0" toLane="0" via=":B22_1_0" dir="l" state="m"/>
    <connection from="B24B23" to="B23A23" fromLane="0" toLane="0" via=":B23_0_0" dir="r" state="M"/>
    <connection from="B24B23" to="B23B22" fromLane="0" toLane="0" via=":B23_1_0" dir="s" state="M"/>
    <connection from="B24C24" to="C24D24" fromLane="0" toLane="0" via=":C24_2_0" dir="s" state="m"/>
    <connection from="B24C24" to="C24C25" fromLane="0" toLane="0" via=":C24_3_0" dir="l" state="m"/>
    <connection from="B25A25" to="A25A26" fromLane="0" toLane="0" via=":A25_0_0" dir="r" state="M"/>
    <connection from="B25B24" to="B24B23" fromLane="0" toLane="0" via=":B24_0_0" dir="s" state="m"/>
    <connection from="B25B24" to="B24C24" fromLane="0" toLane="0" via=":B24_1_0" dir="l" state="m"/>
    <connection from="B26B25" to="B25A25" fromLane="0" toLane="0" via=":B25_0_0" dir="r" state="M"/>
    <connection from="B26B25" to="B25B24" fromLane="0" toLane="0" via=":B25_1_0" dir="s" state="M"/>
    <connection from="B26C26" to="C26D26" fromLane="0" toLane="0" via=":C26_2_0" dir="s" state="m"/>
    <connection from="B26C26" to="C26C27" fromLane="0" toLane="0" via=":C26_3_0" dir="l" state="m"/>
    <connection from="B27A27" to="A27A28" fromLane="0" toLane="0" via=":A27_0_0" dir="r" state="M"/>
    <connection from="B27B26" to="B26B25" fromLane="0" toLane="0" via=":B26_0_0" dir="s" state="m"/>
    <connection from="B27B26" to="B26C26" fromLane="0" toLane="0" via=":B26_1_0" dir="l" state="m"/>
    <connection from="B28B27" to="B27A27" fromLane="0" toLane="0" via=":B27_0_0" dir="r" state="M"/>
    <connection from="B28B27" to="B27B26" fromLane="0" toLane="0" via=":B27_1_0" dir="s" state="M"/>
    <connection from="B28C28" to="C28D28" fromLane="0" toLane="0" via=":C28_2_0" dir="s" state="m"/>
    <connection from="B28C28" to="C28C29" fromLane="0" toLane="0" via=":C28_3_0" dir="l" state="m"/>
    <connection from="B29A29" to="A29A30" fromLane="0" toLane="0" via=":A29_0_0" dir="r" state="M"/>
    <connection from="B29B28" to="B28B27" fromLane="0" toLane="0" via=":B28_0_0" dir="s" state="m"/>
    <connection from="B29B28" to="B28C28" fromLane="0" toLane="0" via=":B28_1_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="l" state="m"/>
    <connection from="B30B29" to="B29A29" fromLane="0" toLane="0" via=":B29_0_0" dir="r" state="M"/>
    <connection from="B30B29" to="B29B28" fromLane="0" toLane="0" via=":B29_1_0" dir="s" state="M"/>
    <connection from="B30C30" to="C30D30" fromLane="0" toLane="0" via=":C30_3_0" dir="s" state="M"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_2_0" dir="s" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_3_0" dir="l" state="m"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_0_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" dir="s" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_2_0" dir="s" state="m"/>
    <connection from="B6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_3_0" dir="l" state="m"/>
    <connection from="B7A7" to="A7A8" fromLane="0" toLane="0" via=":A7_0_0" dir="r" state="M"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_0_0" dir="s" state="m"/>
    <connection from="B7B6" to="B6C6" fromLane="0" toLane="0" via=":B6_1_0" dir="l" state="m"/>
    <connection from="B8B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" dir="r" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_1_0" dir="s" state="M"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_2_0" dir="s" state="m"/>
    <connection from="B8C8" to="C8C9" fromLane="0" toLane="0" via=":C8_3_0" dir="l" state="m"/>
    <connection from="B9A9" to="A9A10" fromLane="0" toLane="0" via=":A9_0_0" dir="r" state="M"/>
    <connection from="B9B8" to="B8B7" fromLane="0" toLane="0" via=":B8_0_0" dir="s" state="m"/>
    <connection from="B9B8" to="B8C8" fromLane="0" toLane="0" via=":B8_1_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_2_0" dir="s" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_2_0" dir="s" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_3_0" dir="s" state="M"/>
    <connection from="C10B10" to="B10A10" fromLane="0" toLane="0" via=":B10_3_0" dir="s" state="M"/>
    <connection from="C10B10" to="B10B9" fromLane="0" toLane="0" via=":B10_4_0" dir="l" state="m"/>
    <connection from="C10C11" to="C11C12" fromLane="0" toLane="0" via=":C11_2_0" dir="s" state="m"/>
    <connection from="C10C11" to="C11B11" fromLane="0" toLane="0" via=":C11_3_0" dir="l" state="m"/>
    <connection from="C10D10" to="D10D9" fromLane="0" toLane="0" via=":D10_5_0" dir="r" state="M"/>
    <connection from="C10D10" to="D10E10" fromLane="0" toLane="0" via=":D10_6_0" dir="s" state="M"/>
    <connection from="C11B11" to="B11A11" fromLane="0" toLane="0" via=":B11_2_0" dir="s" state="m"/>
    <connection from="C11B11" to="B11B10" fromLane="0" toLane="0" via=":B11_3_0" dir="l" state="m"/>
    <connection from="C11C12" to="C12D12" fromLane="0" toLane="0" via=":C12_0_0" dir="r" state="M"/>
    <connection from="C11C12" to="C12C13" fromLane="0" toLane="0" via=":C12_1_0" dir="s" state="M"/>
    <connection from="C12C13" to="C13C14" fromLane="0" toLane="0" via=":C13_2_0" dir="s" state="m"/>
    <connection from="C12C13" to="C13B13" fromLane="0" toLane="0" via=":C13_3_0" dir="l" state="m"/>
    <connection from="C12D12" to="D12D11" fromLane="0" toLane="0" via=":D12_2_0" dir="r" state="M"/>
    <connection from="C12D12" to="D12E12" fromLane="0" toLane="0" via=":D12_3_0" dir="s" state="M"/>
    <connection from="C13B13" to="B13A13" fromLane="0" toLane="0" via=":B13_2_0" dir="s" state="m"/>
    <connection from="C13B13" to="B13B12" fromLane="0" toLane="0" via=":B13_3_0" dir="l" state="m"/>
    <connection from="C13C14" to="C14D14" fromLane="0" toLane="0" via=":C14_0_0" dir="r" state="M"/>
    <connection from="C13C14" to="C14C15" fromLane="0" toLane="0" via=":C14_1_0" dir="s" state="M"/>
    <connection from="C14C15" to="C15C16" fromLane="0" toLane="0" via=":C15_2_0" dir="s" state="m"/>
    <connection from="C14C15" to="C15B15" fromLane="0" toLane="0" via=":C15_3_0" dir="l" state="m"/>
    <connection from="C14D14" to="D14D13" fromLane="0" toLane="0" via=":D14_2_0" dir="r" state="M"/>
    <connection from="C14D14" to="D14E14" fromLane="0" toLane="0" via=":D14_3_0" dir="s" state="M"/>
    <connection from="C15B15" to="B15A15" fromLane="0" toLane="0" via=":B15_2_0" dir="s" state="m"/>
    <connection from="C15B15" to="B15B14" fromLane="0" toLane="0" via=":B15_3_0" dir="l" state="m"/>
    <connection from="C15C16" to="C16D16" fromLane="0" toLane="0" via=":C16_0_0" dir="r" state="M"/>
    <connection from="C15C16" to="C16C17" fromLane="0" toLane="0" via=":C16_1_0" dir="s" state="M"/>
    <connection from="C16C17" to="C17C18" fromLane="0" toLane="0" via=":C17_2_0" dir="s" state="m"/>
    <connection from="C16C17" to="C17B17" fromLane="0" toLane="0" via=":C17_3_0" dir="l" state="m"/>
    <connection from="C16D16" to="D16D15" fromLane="0" toLane="0" via=":D16_2_0" dir="r" state="M"/>
    <connection from="C16D16" to="D16E16" fromLane="0" toLane="0" via=":D16_3_0" dir="s" state="M"/>
    <connection from="C17B17" to="B17A17" fromLane="0" toLane="0" via=":B17_2_0" dir="s" state="m"/>
    <connection from="C17B17" to="B17B16" fromLane="0" toLane="0" via=":B17_3_0" dir="l" state="m"/>
    <connection from="C17C18" to="C18D18" fromLane="0" toLane="0" via=":C18_0_0" dir="r" state="M"/>
    <connection from="C17C18" to="C18C19" fromLane="0" toLane="0" via=":C18_1_0" dir="s" state="M"/>
    <connection from="C18C19" to="C19C20" fromLane="0" toLane="0" via=":C19_2_0" dir="s" state="m"/>
    <connection from="C18C19" to="C19B19" fromLane="0" toLane="0" via=":C19_3_0" dir="l" state="m"/>
    <connection from="C18D18" to="D18D17" fromLane="0" toLane="0" via=":D18_2_0" dir="r" state="M"/>
    <connection from="C18D18" to="D18E18" fromLane="0" toLane="0" via=":D18_3_0" dir="s" state="M"/>
    <connection from="C19B19" to="B19A19" fromLane="0" toLane="0" via=":B19_2_0" dir="s" state="m"/>
    <connection from="C19B19" to="B19B18" fromLane="0" toLane="0" via=":B19_3_0" dir="l" state="m"/>
    <connection from="C19C20" to="C20D20" fromLane="0" toLane="0" via=":C20_2_0" dir="r" state="m"/>
    <connection from="C19C20" to="C20C21" fromLane="0" toLane="0" via=":C20_3_0" dir="s" state="m"/>
    <connection from="C19C20" to="C20B20" fromLane="0" toLane="0" via=":C20_4_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_2_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C20B20" to="B20A20" fromLane="0" toLane="0" via=":B20_3_0" dir="s" state="M"/>
    <connection from="C20B20" to="B20B19" fromLane="0" toLane="0" via=":B20_4_0" dir="l" state="m"/>
    <connection from="C20C21" to="C21C22" fromLane="0" toLane="0" via=":C21_2_0" dir="s" state="m"/>
    <connection from="C20C21" to="C21B21" fromLane="0" toLane="0" via=":C21_3_0" dir="l" state="m"/>
    <connection from="C20D20" to="D20D19" fromLane="0" toLane="0" via=":D20_5_0" dir="r" state="M"/>
    <connection from="C20D20" to="D20E20" fromLane="0" toLane="0" via=":D20_6_0" dir="s" state="M"/>
    <connection from="C21B21" to="B21A21" fromLane="0" toLane="0" via=":B21_2_0" dir="s" state="m"/>
    <connection from="C21B21" to="B21B20" fromLane="0" toLane="0" via=":B21_3_0" dir="l" state="m"/>
    <connection from="C21C22" to="C22D22" fromLane="0" toLane="0" via=":C22_0_0" dir="r" state="M"/>
    <connection from="C21C22" to="C22C23" fromLane="0" toLane="0" via=":C22_1_0" dir="s" state="M"/>
    <connection from="C22C23" to="C23C24" fromLane="0" toLane="0" via=":C23_2_0" dir="s" state="m"/>
    <connection from="C22C23" to="C23B23" fromLane="0" toLane="0" via=":C23_3_0" dir="l" state="m"/>
    <connection from="C22D22" to="D22D21" fromLane="0" toLane="0" via=":D22_2_0" dir="r" state="M"/>
    <connection from="C22D22" to="D22E22" fromLane="0" toLane="0" via=":D22_3_0" dir="s" state="M"/>
    <connection from="C23B23" to="B23A23" fromLane="0" toLane="0" via=":B23_2_0" dir="s" state="m"/>
    <connection from="C23B23" to="B23B22" fromLane="0" toLane="0" via=":B23_3_0" dir="l" state="m"/>
    <connection from="C23C24" to="C24D24" fromLane="0" toLane="0" via=":C24_0_0" dir="r" state="M"/>
    <connection from="C23C24" to="C24C25" fromLane="0" toLane="0" via=":C24_1_0" dir="s" state="M"/>
    <connection from="C24C25" to="C25C26" fromLane="0" toLane="0" via=":C25_2_0" dir="s" state="m"/>
    <connection from="C24C25" to="C25B25" fromLane="0" toLane="0" via=":C25_3_0" dir="l" state="m"/>
    <connection from="C24D24" to="D24D23" fromLane="0" toLane="0" via=":D24_2_0" dir="r" state="M"/>
    <connection from="C24D24" to="D24E24" fromLane="0" toLane="0" via=":D24_3_0" dir="s" state="M"/>
    <connection from="C25B25" to="B25A25" fromLane="0" toLane="0" via=":B25_2_0" dir="s" state="m"/>
    <connection from="C25B25" to="B25B24" fromLane="0" toLane="0" via=":B25_3_0" dir="l" state="m"/>
    <connection from="C25C26" to="C26D26" fromLane="0" toLane="0" via=":C26_0_0" dir="r" state="M"/>
    <connection from="C25C26" to="C26C27" fromLane="0" toLane="0" via=":C26_1_0" dir="s" state="M"/>
    <connection from="C26C27" to="C27C28" fromLane="0" toLane="0" via=":C27_2_0" dir="s" state="m"/>
    <connection from="C26C27" to="C27B27" fromLane="0" toLane="0" via=":C27_3_0" dir="l" state="m"/>
    <connection from="C26D26" to="D26D25" fromLane="0" toLane="0" via=":D26_2_0" dir="r" state="M"/>
    <connection from="C26D26" to="D26E26" fromLane="0" toLane="0" via=":D26_3_0" dir="s" state="M"/>
    <connection from="C27B27" to="B27A27" fromLane="0" toLane="0" via=":B27_2_0" dir="s" state="m"/>
    <connection from="C27B27" to="B27B26" fromLane="0" toLane="0" via=":B27_3_0" dir="l" state="m"/>
    <connection from="C27C28" to="C28D28" fromLane="0" toLane="0" via=":C28_0_0" dir="r" state="M"/>
    <connection from="C27C28" to="C28C29" fromLane="0" toLane="0" via=":C28_1_0" dir="s" state="M"/>
    <connection from="C28C29" to="C29C30" fromLane="0" toLane="0" via=":C29_2_0" dir="s" state="m"/>
    <connection from="C28C29" to="C29B29" fromLane="0" toLane="0" via=":C29_3_0" dir="l" state="m"/>
    <connection from="C28D28" to="D28D27" fromLane="0" toLane="0" via=":D28_2_0" dir="r" state="M"/>
    <connection from="C28D28" to="D28E28" fromLane="0" toLane="0" via=":D28_3_0" dir="s" state="M"/>
    <connection from="C29B29" to="B29A29" fromLane="0" toLane="0" via=":B29_2_0" dir="s" state="m"/>
    <connection from="C29B29" to="B29B28" fromLane="0" toLane="0" via=":B29_3_0" dir="l" state="m"/>
    <connection from="C29C30" to="C30D30" fromLane="0" toLane="0" via=":C30_1_0" dir="r" state="m"/>
    <connection from="C29C30" to="C30B30" fromLane="0" toLane="0" via=":C30_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_2_0" dir="s" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_2_0" dir="r" state="M"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_3_0" dir="s" state="M"/>
    <connection from="C30B30" to="B30B29" fromLane="0" toLane="0" via=":B30_0_0" dir="l" state="m"/>
    <connection from="C30D30" to="D30D29" fromLane="0" toLane="0" via=":D30_2_0" dir="r" state="M"/>
    <connection from="C30D30" to="D30E30" fromLane="0" toLane="0" via=":D30_3_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_2_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="M"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_2_0" dir="s" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_3_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_2_0" dir="r" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_3_0" dir="s" state="M"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_2_0" dir="s" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_0_0" dir="r" state="M"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_1_0" dir="s" state="M"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_2_0" dir="s" state="m"/>
    <connection from="C6C7" to="C7B7" fromLane="0" toLane="0" via=":C7_3_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_2_0" dir="r" state="M"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_3_0" dir="s" state="M"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_2_0" dir="s" state="m"/>
    <connection from="C7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_3_0" dir="l" state="m"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_0_0" dir="r" state="M"/>
    <connection from="C7C8" to="C8C9" fromLane="0" toLane="0" via=":C8_1_0" dir="s" state="M"/>
    <connection from="C8C9" to="C9C10" fromLane="0" toLane="0" via=":C9_2_0" dir="s" state="m"/>
    <connection from="C8C9" to="C9B9" fromLane="0" toLane="0" via=":C9_3_0" dir="l" state="m"/>
    <connection from="C8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_2_0" dir="r" state="M"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_3_0" dir="s" state="M"/>
    <connection from="C9B9" to="B9A9" fromLane="0" toLane="0" via=":B9_2_0" dir="s" state="m"/>
    <connection from="C9B9" to="B9B8" fromLane="0" toLane="0" via=":B9_3_0" dir="l" state="m"/>
    <connection from="C9C10" to="C10D10" fromLane="0" toLane="0" via=":C10_2_0" dir="r" state="m"/>
    <connection from="C9C10" to="C10C11" fromLane="0" toLane="0" via=":C10_3_0" dir="s" state="m"/>
    <connection from="C9C10" to="C10B10" fromLane="0" toLane="0" via=":C10_4_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_1_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_2_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_3_0" dir="l" state="m"/>
    <connection from="D10C10" to="C10C11" fromLane="0" toLane="0" via=":C10_0_0" dir="r" state="M"/>
    <connection from="D10C10" to="C10B10" fromLane="0" toLane="0" via=":C10_1_0" dir="s" state="M"/>
    <connection from="D10D9" to="D9C9" fromLane="0" toLane="0" via=":D9_0_0" dir="r" state="M"/>
    <connection from="D10D9" to="D9D8" fromLane="0" toLane="0" via=":D9_1_0" dir="s" state="M"/>
    <connection from="D10E10" to="E10F10" fromLane="0" toLane="0" via=":E10_5_0" dir="s" state="M"/>
    <connection from="D10E10" to="E10E11" fromLane="0" toLane="0" via=":E10_6_0" dir="l" state="m"/>
    <connection from="D11C11" to="C11C12" fromLane="0" toLane="0" via=":C11_0_0" dir="r" state="M"/>
    <connection from="D11C11" to="C11B11" fromLane="0" toLane="0" via=":C11_1_0" dir="s" state="M"/>
    <connection from="D11D10" to="D10C10" fromLane="0" toLane="0" via=":D10_0_0" dir="r" state="m"/>
    <connection from="D11D10" to="D10D9" fromLane="0" toLane="0" via=":D10_1_0" dir="s" state="m"/>
    <connection from="D11D10" to="D10E10" fromLane="0" toLane="0" via=":D10_2_0" dir="l" state="m"/>
    <connection from="D12D11" to="D11C11" fromLane="0" toLane="0" via=":D11_0_0" dir="r" state="M"/>
    <connection from="D12D11" to="D11D10" fromLane="0" toLane="0" via=":D11_1_0" dir="s" state="M"/>
    <connection from="D12E12" to="E12F12" fromLane="0" toLane="0" via=":E12_2_0" dir="s" state="m"/>
    <connection from="D12E12" to="E12E13" fromLane="0" toLane="0" via=":E12_3_0" dir="l" state="m"/>
    <connection from="D13C13" to="C13C14" fromLane="0" toLane="0" via=":C13_0_0" dir="r" state="M"/>
    <connection from="D13C13" to="C13B13" fromLane="0" toLane="0" via=":C13_1_0" dir="s" state="M"/>
    <connection from="D13D12" to="D12D11" fromLane="0" toLane="0" via=":D12_0_0" dir="s" state="m"/>
    <connection from="D13D12" to="D12E12" fromLane="0" toLane="0" via=":D12_1_0" dir="l" state="m"/>
    <connection from="D14D13" to="D13C13" fromLane="0" toLane="0" via=":D13_0_0" dir="r" state="M"/>
    <connection from="D14D13" to="D13D12" fromLane="0" toLane="0" via=":D13_1_0" dir="s" state="M"/>
    <connection from="D14E14" to="E14F14" fromLane="0" toLane="0" via=":E14_2_0" dir="s" state="m"/>
    <connection from="D14E14" to="E14E15" fromLane="0" toLane="0" via=":E14_3_0" dir="l" state="m"/>
    <connection from="D15C15" to="C15C16" fromLane="0" toLane="0" via=":C15_0_0" dir="r" state="M"/>
    <connection from="D15C15" to="C15B15" fromLane="0" toLane="0" via=":C15_1_0" dir="s" state="M"/>
    <connection from="D15D14" to="D14D13" fromLane="0" toLane="0" via=":D14_0_0" dir="s" state="m"/>
    <connection from="D15D14" to="D14E14" fromLane="0" toLane="0" via=":D14_1_0" dir="l" state="m"/>
    <connection from="D16D15" to="D15C15" fromLane="0" toLane="0" via=":D15_0_0" dir="r" state="M"/>
    <connection from="D16D15" to="D15D14" fromLane="0" toLane="0" via=":D15_1_0" dir="s" state="M"/>
    <connection from="D16E16" to="E16F16" fromLane="0" toLane="0" via=":E16_2_0" dir="s" state="m"/>
    <connection from="D16E16" to="E16E17" fromLane="0" toLane="0" via=":E16_3_0" dir="l" state="m"/>
    <connection from="D17C17" to="C17C18" fromLane="0" toLane="0" via=":C17_0_0" dir="r" state="M"/>
    <connection from="D17C17" to="C17B17" fromLane="0" toLane="0" via=":C17_1_0" dir="s" state="M"/>
    <connection from="D17D16" to="D16D15" fromLane="0" toLane="0" via=":D16_0_0" dir="s" state="m"/>
    <connection from="D17D16" to="D16E16" fromLane="0" toLane="0" via=":D16_1_0" dir="l" state="m"/>
    <connection from="D18D17" to="D17C17" fromLane="0" toLane="0" via=":D17_0_0" dir="r" state="M"/>
    <connection from="D18D17" to="D17D16" fromLane="0" toLane="0" via=":D17_1_0" dir="s" state="M"/>
    <connection from="D18E18" to="E18F18" fromLane="0" toLane="0" via=":E18_2_0" dir="s" state="m"/>
    <connection from="D18E18" to="E18E19" fromLane="0" toLane="0" via=":E18_3_0" dir="l" state="m"/>
    <connection from="D19C19" to="C19C20" fromLane="0" toLane="0" via=":C19_0_0" dir="r" state="M"/>
    <connection from="D19C19" to="C19B19" fromLane="0" toLane="0" via=":C19_1_0" dir="s" state="M"/>
    <connection from="D19D18" to="D18D17" fromLane="0" toLane="0" via=":D18_0_0" dir="s" state="m"/>
    <connection from="D19D18" to="D18E18" fromLane="0" toLane="0" via=":D18_1_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="m"/>
    <connection from="D20C20" to="C20C21" fromLane="0" toLane="0" via=":C20_0_0" dir="r" state="M"/>
    <connection from="D20C20" to="C20B20" fromLane="0" toLane="0" via=":C20_1_0" dir="s" state="M"/>
    <connection from="D20D19" to="D19C19" fromLane="0" toLane="0" via=":D19_0_0" dir="r" state="M"/>
    <connection from="D20D19" to="D19D18" fromLane="0" toLane="0" via=":D19_1_0" dir="s" state="M"/>
    <connection from="D20E20" to="E20F20" fromLane="0" toLane="0" via=":E20_5_0" dir="s" state="M"/>
    <connection from="D20E20" to="E20E21" fromLane="0" toLane="0" via=":E20_6_0" dir="l" state="m"/>
    <connection from="D21C21" to="C21C22" fromLane="0" toLane="0" via=":C21_0_0" dir="r" state="M"/>
    <connection from="D21C21" to="C21B21" fromLane="0" toLane="0" via=":C21_1_0" dir="s" state="M"/>
    <connection from="D21D20" to="D20C20" fromLane="0" toLane="0" via=":D20_0_0" dir="r" state="m"/>
    <connection from="D21D20" to="D20D19" fromLane="0" toLane="0" via=":D20_1_0" dir="s" state="m"/>
    <connection from="D21D20" to="D20E20" fromLane="0" toLane="0" via=":D20_2_0" dir="l" state="m"/>
    <connection from="D22D21" to="D21C21" fromLane="0" toLane="0" via=":D21_0_0" dir="r" state="M"/>
    <connection from="D22D21" to="D21D20" fromLane="0" toLane="0" via=":D21_1_0" dir="s" state="M"/>
    <connection from="D22E22" to="E22F22" fromLane="0" toLane="0" via=":E22_2_0" dir="s" state="m"/>
    <connection from="D22E22" to="E22E23" fromLane="0" toLane="0" via=":E22_3_0" dir="l" state="m"/>
    <connection from="D23C23" to="C23C24" fromLane="0" toLane="0" via=":C23_0_0" dir="r" state="M"/>
    <connection from="D23C23" to="C23B23" fromLane="0" toLane="0" via=":C23_1_0" dir="s" state="M"/>
    <connection from="D23D22" to="D22D21" fromLane="0" toLane="0" via=":D22_0_0" dir="s" state="m"/>
    <connection from="D23D22" to="D22E22" fromLane="0" toLane="0" via=":D22_1_0" dir="l" state="m"/>
    <connection from="D24D23" to="D23C23" fromLane="0" toLane="0" via=":D23_0_0" dir="r" state="M"/>
    <connection from="D24D23" to="D23D22" fromLane="0" toLane="0" via=":D23_1_0" dir="s" state="M"/>
    <connection from="D24E24" to="E24F24" fromLane="0" toLane="0" via=":E24_2_0" dir="s" state="m"/>
    <connection from="D24E24" to="E24E25" fromLane="0" toLane="0" via=":E24_3_0" dir="l" state="m"/>
    <connection from="D25C25" to="C25C26" fromLane="0" toLane="0" via=":C25_0_0" dir="r" state="M"/>
    <connection from="D25C25" to="C25B25" fromLane="0" toLane="0" via=":C25_1_0" dir="s" state="M"/>
    <connection from="D25D24" to="D24D23" fromLane="0" toLane="0" via=":D24_0_0" dir="s" state="m"/>
    <connection from="D25D24" to="D24E24" fromLane="0" toLane="0" via=":D24_1_0" dir="l" state="m"/>
    <connection from="D26D25" to="D25C25" fromLane="0" toLane="0" via=":D25_0_0" dir="r" state="M"/>
    <connection from="D26D25" to="D25D24" fromLane="0" toLane="0" via=":D25_1_0" dir="s" state="M"/>
    <connection from="D26E26" to="E26F26" fromLane="0" toLane="0" via=":E26_2_0" dir="s" state="m"/>
    <connection from="D26E26" to="E26E27" fromLane="0" toLane="0" via=":E26_3_0" dir="l" state="m"/>
    <connection from="D27C27" to="C27C28" fromLane="0" toLane="0" via=":C27_0_0" dir="r" state="M"/>
    <connection from="D27C27" to="C27B27" fromLane="0" toLane="0" via=":C27_1_0" dir="s" state="M"/>
    <connection from="D27D26" to="D26D25" fromLane="0" toLane="0" via=":D26_0_0" dir="s" state="m"/>
    <connection from="D27D26" to="D26E26" fromLane="0" toLane="0" via=":D26_1_0" dir="l" state="m"/>
    <connection from="D28D27" to="D27C27" fromLane="0" toLane="0" via=":D27_0_0" dir="r" state="M"/>
    <connection from="D28D27" to="D27D26" fromLane="0" toLane="0" via=":D27_1_0" dir="s" state="M"/>
    <connection from="D28E28" to="E28F28" fromLane="0" toLane="0" via=":E28_2_0" dir="s" state="m"/>
    <connection from="D28E28" to="E28E29" fromLane="0" toLane="0" via=":E28_3_0" dir="l" state="m"/>
    <connection from="D29C29" to="C29C30" fromLane="0" toLane="0" via=":C29_0_0" dir="r" state="M"/>
    <connection from="D29C29" to="C29B29" fromLane="0" toLane="0" via=":C29_1_0" dir="s" state="M"/>
    <connection from="D29D28" to="D28D27" fromLane="0" toLane="0" via=":D28_0_0" dir="s" state="m"/>
    <connection from="D29D28" to="D28E28" fromLane="0" toLane="0" via=":D28_1_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_2_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" dir="l" state="m"/>
    <connection from="D30C30" to="C30B30" fromLane="0" toLane="0" via=":C30_0_0" dir="s" state="M"/>
    <connection from="D30D29" to="D29C29" fromLane="0" toLane="0" via=":D29_0_0" dir="r" state="M"/>
    <connection from="D30D29" to="D29D28" fromLane="0" toLane="0" via=":D29_1_0" dir="s" state="M"/>
    <connection from="D30E30" to="E30F30" fromLane="0" toLane="0" via=":E30_3_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_0_0" dir="s" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_1_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_2_0" dir="s" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_3_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_1_0" dir="s" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_0_0" dir="s" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_1_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" dir="r" state="M"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" dir="s" state="M"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_2_0" dir="s" state="m"/>
    <connection from="D6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_3_0" dir="l" state="m"/>
    <connection from="D7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_0_0" dir="r" state="M"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_1_0" dir="s" state="M"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_0_0" dir="s" state="m"/>
    <connection from="D7D6" to="D6E6" fromLane="0" toLane="0" via=":D6_1_0" dir="l" state="m"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" dir="r" state="M"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="0" via=":D7_1_0" dir="s" state="M"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_2_0" dir="s" state="m"/>
    <connection from="D8E8" to="E8E9" fromLane="0" toLane="0" via=":E8_3_0" dir="l" state="m"/>
    <connection from="D9C9" to="C9C10" fromLane="0" toLane="0" via=":C9_0_0" dir="r" state="M"/>
    <connection from="D9C9" to="C9B9" fromLane="0" toLane="0" via=":C9_1_0" dir="s" state="M"/>
    <connection from="D9D8" to="D8D7" fromLane="0" toLane="0" via=":D8_0_0" dir="s" state="m"/>
    <connection from="D9D8" to="D8E8" fromLane="0" toLane="0" via=":D8_1_0" dir="l" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_2_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_2_0" dir="s" state="m"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_3_0" dir="s" state="M"/>
    <connection from="E10D10" to="D10C10" fromLane="0" toLane="0" via=":D10_3_0" dir="s" state="M"/>
    <connection from="E10D10" to="D10D9" fromLane="0" toLane="0" via=":D10_4_0" dir="l" state="m"/>
    <connection from="E10E11" to="E11E12" fromLane="0" toLane="0" via=":E11_2_0" dir="s" state="m"/>
    <connection from="E10E11" to="E11D11" fromLane="0" toLane="0" via=":E11_3_0" dir="l" state="m"/>
    <connection from="E10F10" to="F10F9" fromLane="0" toLane="0" via=":F10_5_0" dir="r" state="M"/>
    <connection from="E10F10" to="F10G10" fromLane="0" toLane="0" via=":F10_6_0" dir="s" state="M"/>
    <connection from="E11D11" to="D11C11" fromLane="0" toLane="0" via=":D11_2_0" dir="s" state="m"/>
    <connection from="E11D11" to="D11D10" fromLane="0" toLane="0" via=":D11_3_0" dir="l" state="m"/>
    <connection from="E11E12" to="E12F12" fromLane="0" toLane="0" via=":E12_0_0" dir="r" state="M"/>
    <connection from="E11E12" to="E12E13" fromLane="0" toLane="0" via=":E12_1_0" dir="s" state="M"/>
    <connection from="E12E13" to="E13E14" fromLane="0" toLane="0" via=":E13_2_0" dir="s" state="m"/>
    <connection from="E12E13" to="E13D13" fromLane="0" toLane="0" via=":E13_3_0" dir="l" state="m"/>
    <connection from="E12F12" to="F12F11" fromLane="0" toLane="0" via=":F12_2_0" dir="r" state="M"/>
    <connection from="E12F12" to="F12G12" fromLane="0" toLane="0" via=":F12_3_0" dir="s" state="M"/>
    <connection from="E13D13" to="D13C13" fromLane="0" toLane="0" via=":D13_2_0" dir="s" state="m"/>
    <connection from="E13D13" to="D13D12" fromLane="0" toLane="0" via=":D13_3_0" dir="l" state="m"/>
    <connection from="E13E14" to="E14F14" fromLane="0" toLane="0" via=":E14_0_0" dir="r" state="M"/>
    <connection from="E13E14" to="E14E15" fromLane="0" toLane="0" via=":E14_1_0" dir="s" state="M"/>
    <connection from="E14E15" to="E15E16" fromLane="0" toLane="0" via=":E15_2_0" dir="s" state="m"/>
    <connection from="E14E15" to="E15D15" fromLane="0" toLane="0" via=":E15_3_0" dir="l" state="m"/>
    <connection from="E14F14" to="F14F13" fromLane="0" toLane="0" via=":F14_2_0" dir="r" state="M"/>
    <connection from="E14F14" to="F14G14" fromLane="0" toLane="0" via=":F14_3_0" dir="s" state="M"/>
    <connection from="E15D15" to="D15C15" fromLane="0" toLane="0" via=":D15_2_0" dir="s" state="m"/>
    <connection from="E15D15" to="D15D14" fromLane="0" toLane="0" via=":D15_3_0" dir="l" state="m"/>
    <connection from="E15E16" to="E16F16" fromLane="0" toLane="0" via=":E16_0_0" dir="r" state="M"/>
    <connection from="E15E16" to="E16E17" fromLane="0" toLane="0" via=":E16_1_0" dir="s" state="M"/>
    <connection from="E16E17" to="E17E18" fromLane="0" toLane="0" via=":E17_2_0" dir="s" state="m"/>
    <connection from="E16E17" to="E17D17" fromLane="0" toLane="0" via=":E17_3_0" dir="l" state="m"/>
    <connection from="E16F16" to="F16F15" fromLane="0" toLane="0" via=":F16_2_0" dir="r" state="M"/>
    <connection from="E16F16" to="F16G16" fromLane="0" toLane="0" via=":F16_3_0" dir="s" state="M"/>
    <connection from="E17D17" to="D17C17" fromLane="0" toLane="0" via=":D17_2_0" dir="s" state="m"/>
    <connection from="E17D17" to="D17D16" fromLane="0" toLane="0" via=":D17_3_0" dir="l" state="m"/>
    <connection from="E17E18" to="E18F18" fromLane="0" toLane="0" via=":E18_0_0" dir="r" state="M"/>
    <connection from="E17E18" to="E18E19" fromLane="0" toLane="0" via=":E18_1_0" dir="s" state="M"/>
    <connection from="E18E19" to="E19E20" fromLane="0" toLane="0" via=":E19_2_0" dir="s" state="m"/>
    <connection from="E18E19" to="E19D19" fromLane="0" toLane="0" via=":E19_3_0" dir="l" state="m"/>
    <connection from="E18F18" to="F18F17" fromLane="0" toLane="0" via=":F18_2_0" dir="r" state="M"/>
    <connection from="E18F18" to="F18G18" fromLane="0" toLane="0" via=":F18_3_0" dir="s" state="M"/>
    <connection from="E19D19" to="D19C19" fromLane="0" toLane="0" via=":D19_2_0" dir="s" state="m"/>
    <connection from="E19D19" to="D19D18" fromLane="0" toLane="0" via=":D19_3_0" dir="l" state="m"/>
    <connection from="E19E20" to="E20F20" fromLane="0" toLane="0" via=":E20_2_0" dir="r" state="m"/>
    <connection from="E19E20" to="E20E21" fromLane="0" toLane="0" via=":E20_3_0" dir="s" state="m"/>
    <connection from="E19E20" to="E20D20" fromLane="0" toLane="0" via=":E20_4_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_2_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_3_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="E20D20" to="D20C20" fromLane="0" toLane="0" via=":D20_3_0" dir="s" state="M"/>
    <connection from="E20D20" to="D20D19" fromLane="0" toLane="0" via=":D20_4_0" dir="l" state="m"/>
    <connection from="E20E21" to="E21E22" fromLane="0" toLane="0" via=":E21_2_0" dir="s" state="m"/>
    <connection from="E20E21" to="E21D21" fromLane="0" toLane="0" via=":E21_3_0" dir="l" state="m"/>
    <connection from="E20F20" to="F20F19" fromLane="0" toLane="0" via=":F20_5_0" dir="r" state="M"/>
    <connection from="E20F20" to="F20G20" fromLane="0" toLane="0" via=":F20_6_0" dir="s" state="M"/>
    <connection from="E21D21" to="D21C21" fromLane="0" toLane="0" via=":D21_2_0" dir="s" state="m"/>
    <connection from="E21D21" to="D21D20" fromLane="0" toLane="0" via=":D21_3_0" dir="l" state="m"/>
    <connection from="E21E22" to="E22F22" fromLane="0" toLane="0" via=":E22_0_0" dir="r" state="M"/>
    <connection from="E21E22" to="E22E23" fromLane="0" toLane="0" via=":E22_1_0" dir="s" state="M"/>
    <connection from="E22E23" to="E23E24" fromLane="0" toLane="0" via=":E23_2_0" dir="s" state="m"/>
    <connection from="E22E23" to="E23D23" fromLane="0" toLane="0" via=":E23_3_0" dir="l" state="m"/>
    <connection from="E22F22" to="F22F21" fromLane="0" toLane="0" via=":F22_2_0" dir="r" state="M"/>
    <connection from="E22F22" to="F22G22" fromLane="0" toLane="0" via=":F22_3_0" dir="s" state="M"/>
    <connection from="E23D23" to="D23C23" fromLane="0" toLane="0" via=":D23_2_0" dir="s" state="m"/>
    <connection from="E23D23" to="D23D22" fromLane="0" toLane="0" via=":D23_3_0" dir="l" state="m"/>
    <connection from="E23E24" to="E24F24" fromLane="0" toLane="0" via=":E24_0_0" dir="r" state="M"/>
    <connection from="E23E24" to="E24E25" fromLane="0" toLane="0" via=":E24_1_0" dir="s" state="M"/>
    <connection from="E24E25" to="E25E26" fromLane="0" toLane="0" via=":E25_2_0" dir="s" state="m"/>
    <connection from="E24E25" to="E25D25" fromLane="0" toLane="0" via=":E25_3_0" dir="l" state="m"/>
    <connection from="E24F24" to="F24F23" fromLane="0" toLane="0" via=":F24_2_0" dir="r" state="M"/>
    <connection from="E24F24" to="F24G24" fromLane="0" toLane="0" via=":F24_3_0" dir="s" state="M"/>
    <connection from="E25D25" to="D25C25" fromLane="0" toLane="0" via=":D25_2_0" dir="s" state="m"/>
    <connection from="E25D25" to="D25D24" fromLane="0" toLane="0" via=":D25_3_0" dir="l" state="m"/>
    <connection from="E25E26" to="E26F26" fromLane="0" toLane="0" via=":E26_0_0" dir="r" state="M"/>
    <connection from="E25E26" to="E26E27" fromLane="0" toLane="0" via=":E26_1_0" dir="s" state="M"/>
    <connection from="E26E27" to="E27E28" fromLane="0" toLane="0" via=":E27_2_0" dir="s" state="m"/>
    <connection from="E26E27" to="E27D27" fromLane="0" toLane="0" via=":E27_3_0" dir="l" state="m"/>
    <connection from="E26F26" to="F26F25" fromLane="0" toLane="0" via=":F26_2_0" dir="r" state="M"/>
    <connection from="E26F26" to="F26G26" fromLane="0" toLane="0" via=":F26_3_0" dir="s" state="M"/>
    <connection from="E27D27" to="D27C27" fromLane="0" toLane="0" via=":D27_2_0" dir="s" state="m"/>
    <connection from="E27D27" to="D27D26" fromLane="0" toLane="0" via=":D27_3_0" dir="l" state="m"/>
    <connection from="E27E28" to="E28F28" fromLane="0" toLane="0" via=":E28_0_0" dir="r" state="M"/>
    <connection from="E27E28" to="E28E29" fromLane="0" toLane="0" via=":E28_1_0" dir="s" state="M"/>
    <connection from="E28E29" to="E29E30" fromLane="0" toLane="0" via=":E29_2_0" dir="s" state="m"/>
    <connection from="E28E29" to="E29D29" fromLane="0" toLane="0" via=":E29_3_0" dir="l" state="m"/>
    <connection from="E28F28" to="F28F27" fromLane="0" toLane="0" via=":F28_2_0" dir="r" state="M"/>
    <connection from="E28F28" to="F28G28" fromLane="0" toLane="0" via=":F28_3_0" dir="s" state="M"/>
    <connection from="E29D29" to="D29C29" fromLane="0" toLane="0" via=":D29_2_0" dir="s" state="m"/>
    <connection from="E29D29" to="D29D28" fromLane="0" toLane="0" via=":D29_3_0" dir="l" state="m"/>
    <connection from="E29E30" to="E30F30" fromLane="0" toLane="0" via=":E30_1_0" dir="r" state="m"/>
    <connection from="E29E30" to="E30D30" fromLane="0" toLane="0" via=":E30_2_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_2_0" dir="s" state="m"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_3_0" dir="l" state="m"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_2_0" dir="r" state="M"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_3_0" dir="s" state="M"/>
    <connection from="E30D30" to="D30C30" fromLane="0" toLane="0" via=":D30_0_0" dir="s" state="M"/>
    <connection from="E30D30" to="D30D29" fromLane="0" toLane="0" via=":D30_1_0" dir="l" state="m"/>
    <connection from="E30F30" to="F30F29" fromLane="0" toLane="0" via=":F30_2_0" dir="r" state="M"/>
    <connection from="E30F30" to="F30G30" fromLane="0" toLane="0" via=":F30_3_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_2_0" dir="s" state="m"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_2_0" dir="s" state="m"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_3_0" dir="l" state="m"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_2_0" dir="r" state="M"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_3_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_2_0" dir="s" state="m"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_3_0" dir="l" state="m"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_0_0" dir="r" state="M"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_1_0" dir="s" state="M"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="0" via=":E7_2_0" dir="s" state="m"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_3_0" dir="l" state="m"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_2_0" dir="r" state="M"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_3_0" dir="s" state="M"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_2_0" dir="s" state="m"/>
    <connection from="E7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_3_0" dir="l" state="m"/>
    <connection from="E7E8" to="E8F8" fromLane="0" toLane="0" via=":E8_0_0" dir="r" state="M"/>
    <connection from="E7E8" to="E8E9" fromLane="0" toLane="0" via=":E8_1_0" dir="s" state="M"/>
    <connection from="E8E9" to="E9E10" fromLane="0" toLane="0" via=":E9_2_0" dir="s" state="m"/>
    <connection from="E8E9" to="E9D9" fromLane="0" toLane="0" via=":E9_3_0" dir="l" state="m"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_2_0" dir="r" state="M"/>
    <connection from="E8F8" to="F8G8" fromLane="0" toLane="0" via=":F8_3_0" dir="s" state="M"/>
    <connection from="E9D9" to="D9C9" fromLane="0" toLane="0" via=":D9_2_0" dir="s" state="m"/>
    <connection from="E9D9" to="D9D8" fromLane="0" toLane="0" via=":D9_3_0" dir="l" state="m"/>
    <connection from="E9E10" to="E10F10" fromLane="0" toLane="0" via=":E10_2_0" dir="r" state="m"/>
    <connection from="E9E10" to="E10E11" fromLane="0" toLane="0" via=":E10_3_0" dir="s" state="m"/>
    <connection from="E9E10" to="E10D10" fromLane="0" toLane="0" via=":E10_4_0" dir="l" state="m"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="M"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_1_0" dir="s" state="M"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_2_0" dir="s" state="M"/>
    <connection from="F0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_3_0" dir="l" state="m"/>
    <connection from="F10E10" to="E10E11" fromLane="0" toLane="0" via=":E10_0_0" dir="r" state="M"/>
    <connection from="F10E10" to="E10D10" fromLane="0" toLane="0" via=":E10_1_0" dir="s" state="M"/>
    <connection from="F10F9" to="F9E9" fromLane="0" toLane="0" via=":F9_0_0" dir="r" state="M"/>
    <connection from="F10F9" to="F9F8" fromLane="0" toLane="0" via=":F9_1_0" dir="s" state="M"/>
    <connection from="F10G10" to="G10H10" fromLane="0" toLane="0" via=":G10_5_0" dir="s" state="M"/>
    <connection from="F10G10" to="G10G11" fromLane="0" toLane="0" via=":G10_6_0" dir="l" state="m"/>
    <connection from="F11E11" to="E11E12" fromLane="0" toLane="0" via=":E11_0_0" dir="r" state="M"/>
    <connection from="F11E11" to="E11D11" fromLane="0" toLane="0" via=":E11_1_0" dir="s" state="M"/>
    <connection from="F11F10" to="F10E10" fromLane="0" toLane="0" via=":F10_0_0" dir="r" state="m"/>
    <connection from="F11F10" to="F10F9" fromLane="0" toLane="0" via=":F10_1_0" dir="s" state="m"/>
    <connection from="F11F10" to="F10G10" fromLane="0" toLane="0" via=":F10_2_0" dir="l" state="m"/>
    <connection from="F12F11" to="F11E11" fromLane="0" toLane="0" via=":F11_0_0" dir="r" state="M"/>
    <connection from="F12F11" to="F11F10" fromLane="0" toLane="0" via=":F11_1_0" dir="s" state="M"/>
    <connection from="F12G12" to="G12H12" fromLane="0" toLane="0" via=":G12_2_0" dir="s" state="m"/>
    <connection from="F12G12" to="G12G13" fromLane="0" toLane="0" via=":G12_3_0" dir="l" state="m"/>
    <connection from="F13E13" to="E13E14" fromLane="0" toLane="0" via=":E13_0_0" dir="r" state="M"/>
    <connection from="F13E13" to="E13D13" fromLane="0" toLane="0" via=":E13_1_0" dir="s" state="M"/>
    <connection from="F13F12" to="F12F11" fromLane="0" toLane="0" via=":F12_0_0" dir="s" state="m"/>
    <connection from="F13F12" to="F12G12" fromLane="0" toLane="0" via=":F12_1_0" dir="l" state="m"/>
    <connection from="F14F13" to="F13E13" fromLane="0" toLane="0" via=":F13_0_0" dir="r" state="M"/>
    <connection from="F14F13" to="F13F12" fromLane="0" toLane="0" via=":F13_1_0" dir="s" state="M"/>
    <connection from="F14G14" to="G14H14" fromLane="0" toLane="0" via=":G14_2_0" dir="s" state="m"/>
    <connection from="F14G14" to="G14G15" fromLane="0" toLane="0" via=":G14_3_0" dir="l" state="m"/>
    <connection from="F15E15" to="E15E16" fromLane="0" toLane="0" via=":E15_0_0" dir="r" state="M"/>
    <connection from="F15E15" to="E15D15" fromLane="0" toLane="0" via=":E15_1_0" dir="s" state="M"/>
    <connection from="F15F14" to="F14F13" fromLane="0" toLane="0" via=":F14_0_0" dir="s" state="m"/>
    <connection from="F15F14" to="F14G14" fromLane="0" toLane="0" via=":F14_1_0" dir="l" state="m"/>
    <connection from="F16F15" to="F15E15" fromLane="0" toLane="0" via=":F15_0_0" dir="r" state="M"/>
    <connection from="F16F15" to="F15F14" fromLane="0" toLane="0" via=":F15_1_0" dir="s" state="M"/>
    <connection from="F16G16" to="G16H16" fromLane="0" toLane="0" via=":G16_2_0" dir="s" state="m"/>
    <connection from="F16G16" to="G16G17" fromLane="0" toLane="0" via=":G16_3_0" dir="l" state="m"/>
    <connection from="F17E17" to="E17E18" fromLane="0" toLane="0" via=":E17_0_0" dir="r" state="M"/>
    <connection from="F17E17" to="E17D17" fromLane="0" toLane="0" via=":E17_1_0" dir="s" state="M"/>
    <connection from="F17F16" to="F16F15" fromLane="0" toLane="0" via=":F16_0_0" dir="s" state="m"/>
    <connection from="F17F16" to="F16G16" fromLane="0" toLane="0" via=":F16_1_0" dir="l" state="m"/>
    <connection from="F18F17" to="F17E17" fromLane="0" toLane="0" via=":F17_0_0" dir="r" state="M"/>
    <connection from="F18F17" to="F17F16" fromLane="0" toLane="0" via=":F17_1_0" dir="s" state="M"/>
    <connection from="F18G18" to="G18H18" fromLane="0" toLane="0" via=":G18_2_0" dir="s" state="m"/>
    <connection from="F18G18" to="G18G19" fromLane="0" toLane="0" via=":G18_3_0" dir="l" state="m"/>
    <connection from="F19E19" to="E19E20" fromLane="0" toLane="0" via=":E19_0_0" dir="r" state="M"/>
    <connection from="F19E19" to="E19D19" fromLane="0" toLane="0" via=":E19_1_0" dir="s" state="M"/>
    <connection from="F19F18" to="F18F17" fromLane="0" toLane="0" via=":F18_0_0" dir="s" state="m"/>
    <connection from="F19F18" to="F18G18" fromLane="0" toLane="0" via=":F18_1_0" dir="l" state="m"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" dir="r" state="m"/>
    <connection from="F1F0" to="F0G0" fromLane="0" toLane="0" via=":F0_1_0" dir="l" state="m"/>
    <connection from="F20E20" to="E20E21" fromLane="0" toLane="0" via=":E20_0_0" dir="r" state="M"/>
    <connection from="F20E20" to="E20D20" fromLane="0" toLane="0" via=":E20_1_0" dir="s" state="M"/>
    <connection from="F20F19" to="F19E19" fromLane="0" toLane="0" via=":F19_0_0" dir="r" state="M"/>
    <connection from="F20F19" to="F19F18" fromLane="0" toLane="0" via=":F19_1_0" dir="s" state="M"/>
    <connection from="F20G20" to="G20H20" fromLane="0" toLane="0" via=":G20_5_0" dir="s" state="M"/>
    <connection from="F20G20" to="G20G21" fromLane="0" toLane="0" via=":G20_6_0" dir="l" state="m"/>
    <connection from="F21E21" to="E21E22" fromLane="0" toLane="0" via=":E21_0_0" dir="r" state="M"/>
    <connection from="F21E21" to="E21D21" fromLane="0" toLane="0" via=":E21_1_0" dir="s" state="M"/>
    <connection from="F21F20" to="F20E20" fromLane="0" toLane="0" via=":F20_0_0" dir="r" state="m"/>
    <connection from="F21F20" to="F20F19" fromLane="0" toLane="0" via=":F20_1_0" dir="s" state="m"/>
    <connection from="F21F20" to="F20G20" fromLane="0" toLane="0" via=":F20_2_0" dir="l" state="m"/>
    <connection from="F22F21" to="F21E21" fromLane="0" toLane="0" via=":F21_0_0" dir="r" state="M"/>
    <connection from="F22F21" to="F21F20" fromLane="0" toLane="0" via=":F21_1_0" dir="s" state="M"/>
    <connection from="F22G22" to="G22H22" fromLane="0" toLane="0" via=":G22_2_0" dir="s" state="m"/>
    <connection from="F22G22" to="G22G23" fromLane="0" toLane="0" via=":G22_3_0" dir="l" state="m"/>
    <connection from="F23E23" to="E23E24" fromLane="0" toLane="0" via=":E23_0_0" dir="r" state="M"/>
    <connection from="F23E23" to="E23D23" fromLane="0" toLane="0" via=":E23_1_0" dir="s" state="M"/>
    <connection from="F23F22" to="F22F21" fromLane="0" toLane="0" via=":F22_0_0" dir="s" state="m"/>
    <connection from="F23F22" to="F22G22" fromLane="0" toLane="0" via=":F22_1_0" dir="l" state="m"/>
    <connection from="F24F23" to="F23E23" fromLane="0" toLane="0" via=":F23_0_0" dir="r" state="M"/>
    <connection from="F24F23" to="F23F22" fromLane="0" toLane="0" via=":F23_1_0" dir="s" state="M"/>
    <connection from="F24G24" to="G24H24" fromLane="0" toLane="0" via=":G24_2_0" dir="s" state="m"/>
    <connection from="F24G24" to="G24G25" fromLane="0" toLane="0" via=":G24_3_0" dir="l" state="m"/>
    <connection from="F25E25" to="E25E26" fromLane="0" toLane="0" via=":E25_0_0" dir="r" state="M"/>
    <connection from="F25E25" to="E25D25" fromLane="0" toLane="0" via=":E25_1_0" dir="s" state="M"/>
    <connection from="F25F24" to="F24F23" fromLane="0" toLane="0" via=":F24_0_0" dir="s" state="m"/>
    <connection from="F25F24" to="F24G24" fromLane="0" toLane="0" via=":F24_1_0" dir="l" state="m"/>
    <connection from="F26F25" to="F25E25" fromLane="0" toLane="0" via=":F25_0_0" dir="r" state="M"/>
    <connection from="F26F25" to="F25F24" fromLane="0" toLane="0" via=":F25_1_0" dir="s" state="M"/>
    <connection from="F26G26" to="G26H26" fromLane="0" toLane="0" via=":G26_2_0" dir="s" state="m"/>
    <connection from="F26G26" to="G26G27" fromLane="0" toLane="0" via=":G26_3_0" dir="l" state="m"/>
    <connection from="F27E27" to="E27E28" fromLane="0" toLane="0" via=":E27_0_0" dir="r" state="M"/>
    <connection from="F27E27" to="E27D27" fromLane="0" toLane="0" via=":E27_1_0" dir="s" state="M"/>
    <connection from="F27F26" to="F26F25" fromLane="0" toLane="0" via=":F26_0_0" dir="s" state="m"/>
    <connection from="F27F26" to="F26G26" fromLane="0" toLane="0" via=":F26_1_0" dir="l" state="m"/>
    <connection from="F28F27" to="F27E27" fromLane="0" toLane="0" via=":F27_0_0" dir="r" state="M"/>
    <connection from="F28F27" to="F27F26" fromLane="0" toLane="0" via=":F27_1_0" dir="s" state="M"/>
    <connection from="F28G28" to="G28H28" fromLane="0" toLane="0" via=":G28_2_0" dir="s" state="m"/>
    <connection from="F28G28" to="G28G29" fromLane="0" toLane="0" via=":G28_3_0" dir="l" state="m"/>
    <connection from="F29E29" to="E29E30" fromLane="0" toLane="0" via=":E29_0_0" dir="r" state="M"/>
    <connection from="F29E29" to="E29D29" fromLane="0" toLane="0" via=":E29_1_0" dir="s" state="M"/>
    <connection from="F29F28" to="F28F27" fromLane="0" toLane="0" via=":F28_0_0" dir="s" state="m"/>
    <connection from="F29F28" to="F28G28" fromLane="0" toLane="0" via=":F28_1_0" dir="l" state="m"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" dir="r" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" dir="s" state="M"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_2_0" dir="s" state="m"/>
    <connection from="F2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_3_0" dir="l" state="m"/>
    <connection from="F30E30" to="E30D30" fromLane="0" toLane="0" via=":E30_0_0" dir="s" state="M"/>
    <connection from="F30F29" to="F29E29" fromLane="0" toLane="0" via=":F29_0_0" dir="r" state="M"/>
    <connection from="F30F29" to="F29F28" fromLane="0" toLane="0" via=":F29_1_0" dir="s" state="M"/>
    <connection from="F30G30" to="G30H30" fromLane="0" toLane="0" via=":G30_3_0" dir="s" state="M"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="M"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_0_0" dir="s" state="m"/>
    <connection from="F3F2" to="F2G2" fromLane="0" toLane="0" via=":F2_1_0" dir="l" state="m"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" dir="r" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" dir="s" state="M"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_2_0" dir="s" state="m"/>
    <connection from="F4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_3_0" dir="l" state="m"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_0_0" dir="r" state="M"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_1_0" dir="s" state="M"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_0_0" dir="s" state="m"/>
    <connection from="F5F4" to="F4G4" fromLane="0" toLane="0" via=":F4_1_0" dir="l" state="m"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" dir="r" state="M"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_1_0" dir="s" state="M"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_2_0" dir="s" state="m"/>
    <connection from="F6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_3_0" dir="l" state="m"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_0_0" dir="r" state="M"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_1_0" dir="s" state="M"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_0_0" dir="s" state="m"/>
    <connection from="F7F6" to="F6G6" fromLane="0" toLane="0" via=":F6_1_0" dir="l" state="m"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_0_0" dir="r" state="M"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="0" via=":F7_1_0" dir="s" state="M"/>
    <connection from="F8G8" to="G8H8" fromLane="0" toLane="0" via=":G8_2_0" dir="s" state="m"/>
    <connection from="F8G8" to="G8G9" fromLane="0" toLane="0" via=":G8_3_0" dir="l" state="m"/>
    <connection from="F9E9" to="E9E10" fromLane="0" toLane="0" via=":E9_0_0" dir="r" state="M"/>
    <connection from="F9E9" to="E9D9" fromLane="0" toLane="0" via=":E9_1_0" dir="s" state="M"/>
    <connection from="F9F8" to="F8F7" fromLane="0" toLane="0" via=":F8_0_0" dir="s" state="m"/>
    <connection from="F9F8" to="F8G8" fromLane="0" toLane="0" via=":F8_1_0" dir="l" state="m"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_2_0" dir="s" state="M"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_2_0" dir="s" state="m"/>
    <connection from="G0G1" to="G1F1" fromLane="0" toLane="0" via=":G1_3_0" dir="l" state="m"/>
    <connection from="G0H0" to="H0I0" fromLane="0" toLane="0" via=":H0_2_0" dir="s" state="M"/>
    <connection from="G10F10" to="F10E10" fromLane="0" toLane="0" via=":F10_3_0" dir="s" state="M"/>
    <connection from="G10F10" to="F10F9" fromLane="0" toLane="0" via=":F10_4_0" dir="l" state="m"/>
    <connection from="G10G11" to="G11G12" fromLane="0" toLane="0" via=":G11_2_0" dir="s" state="m"/>
    <connection from="G10G11" to="G11F11" fromLane="0" toLane="0" via=":G11_3_0" dir="l" state="m"/>
    <connection from="G10H10" to="H10H9" fromLane="0" toLane="0" via=":H10_5_0" dir="r" state="M"/>
    <connection from="G10H10" to="H10I10" fromLane="0" toLane="0" via=":H10_6_0" dir="s" state="M"/>
    <connection from="G11F11" to="F11E11" fromLane="0" toLane="0" via=":F11_2_0" dir="s" state="m"/>
    <connection from="G11F11" to="F11F10" fromLane="0" toLane="0" via=":F11_3_0" dir="l" state="m"/>
    <connection from="G11G12" to="G12H12" fromLane="0" toLane="0" via=":G12_0_0" dir="r" state="M"/>
    <connection from="G11G12" to="G12G13" fromLane="0" toLane="0" via=":G12_1_0" dir="s" state="M"/>
    <connection from="G12G13" to="G13G14" fromLane="0" toLane="0" via=":G13_2_0" dir="s" state="m"/>
    <connection from="G12G13" to="G13F13" fromLane="0" toLane="0" via=":G13_3_0" dir="l" state="m"/>
    <connection from="G12H12" to="H12H11" fromLane="0" toLane="0" via=":H12_2_0" dir="r" state="M"/>
    <connection from="G12H12" to="H12I12" fromLane="0" toLane="0" via=":H12_3_0" dir="s" state="M"/>
    <connection from="G13F13" to="F13E13" fromLane="0" toLane="0" via=":F13_2_0" dir="s" state="m"/>
    <connection from="G13F13" to="F13F12" fromLane="0" toLane="0" via=":F13_3_0" dir="l" state="m"/>
    <connection from="G13G14" to="G14H14" fromLane="0" toLane="0" via=":G14_0_0" dir="r" state="M"/>
    <connection from="G13G14" to="G14G15" fromLane="0" toLane="0" via=":G14_1_0" dir="s" state="M"/>
    <connection from="G14G15" to="G15G16" fromLane="0" toLane="0" via=":G15_2_0" dir="s" state="m"/>
    <connection from="G14G15" to="G15F15" fromLane="0" toLane="0" via=":G15_3_0" dir="l" state="m"/>
    <connection from="G14H14" to="H14H13" fromLane="0" toLane="0" via=":H14_2_0" dir="r" state="M"/>
    <connection from="G14H14" to="H14I14" fromLane="0" toLane="0" via=":H14_3_0" dir="s" state="M"/>
    <connection from="G15F15" to="F15E15" fromLane="0" toLane="0" via=":F15_2_0" dir="s" state="m"/>
    <connection from="G15F15" to="F15F14" fromLane="0" toLane="0" via=":F15_3_0" dir="l" state="m"/>
    <connection from="G15G16" to="G16H16" fromLane="0" toLane="0" via=":G16_0_0" dir="r" state="M"/>
    <connection from="G15G16" to="G16G17" fromLane="0" toLane="0" via=":G16_1_0" dir="s" state="M"/>
    <connection from="G16G17" to="G17G18" fromLane="0" toLane="0" via=":G17_2_0" dir="s" state="m"/>
    <connection from="G16G17" to="G17F17" fromLane="0" toLane="0" via=":G17_3_0" dir="l" state="m"/>
    <connection from="G16H16" to="H16H15" fromLane="0" toLane="0" via=":H16_2_0" dir="r" state="M"/>
    <connection from="G16H16" to="H16I16" fromLane="0" toLane="0" via=":H16_3_0" dir="s" state="M"/>
    <connection from="G17F17" to="F17E17" fromLane="0" toLane="0" via=":F17_2_0" dir="s" state="m"/>
    <connection from="G17F17" to="F17F16" fromLane="0" toLane="0" via=":F17_3_0" dir="l" state="m"/>
    <connection from="G17G18" to="G18H18" fromLane="0" toLane="0" via=":G18_0_0" dir="r" state="M"/>
    <connection from="G17G18" to="G18G19" fromLane="0" toLane="0" via=":G18_1_0" dir="s" state="M"/>
    <connection from="G18G19" to="G19G20" fromLane="0" toLane="0" via=":G19_2_0" dir="s" state="m"/>
    <connection from="G18G19" to="G19F19" fromLane="0" toLane="0" via=":G19_3_0" dir="l" state="m"/>
    <connection from="G18H18" to="H18H17" fromLane="0" toLane="0" via=":H18_2_0" dir="r" state="M"/>
    <connection from="G18H18" to="H18I18" fromLane="0" toLane="0" via=":H18_3_0" dir="s" state="M"/>
    <connection from="G19F19" to="F19E19" fromLane="0" toLane="0" via=":F19_2_0" dir="s" state="m"/>
    <connection from="G19F19" to="F19F18" fromLane="0" toLane="0" via=":F19_3_0" dir="l" state="m"/>
    <connection from="G19G20" to="G20H20" fromLane="0" toLane="0" via=":G20_2_0" dir="r" state="m"/>
    <connection from="G19G20" to="G20G21" fromLane="0" toLane="0" via=":G20_3_0" dir="s" state="m"/>
    <connection from="G19G20" to="G20F20" fromLane="0" toLane="0" via=":G20_4_0" dir="l" state="m"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_2_0" dir="s" state="m"/>
    <connection from="G1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_3_0" dir="l" state="m"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_0_0" dir="r" state="M"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_1_0" dir="s" state="M"/>
    <connection from="G20F20" to="F20E20" fromLane="0" toLane="0" via=":F20_3_0" dir="s" state="M"/>
    <connection from="G20F20" to="F20F19" fromLane="0" toLane="0" via=":F20_4_0" dir="l" state="m"/>
    <connection from="G20G21" to="G21G22" fromLane="0" toLane="0" via=":G21_2_0" dir="s" state="m"/>
    <connection from="G20G21" to="G21F21" fromLane="0" toLane="0" via=":G21_3_0" dir="l" state="m"/>
    <connection from="G20H20" to="H20H19" fromLane="0" toLane="0" via=":H20_5_0" dir="r" state="M"/>
    <connection from="G20H20" to="H20I20" fromLane="0" toLane="0" via=":H20_6_0" dir="s" state="M"/>
    <connection from="G21F21" to="F21E21" fromLane="0" toLane="0" via=":F21_2_0" dir="s" state="m"/>
    <connection from="G21F21" to="F21F20" fromLane="0" toLane="0" via=":F21_3_0" dir="l" state="m"/>
    <connection from="G21G22" to="G22H22" fromLane="0" toLane="0" via=":G22_0_0" dir="r" state="M"/>
    <connection from="G21G22" to="G22G23" fromLane="0" toLane="0" via=":G22_1_0" dir="s" state="M"/>
    <connection from="G22G23" to="G23G24" fromLane="0" toLane="0" via=":G23_2_0" dir="s" state="m"/>
    <connection from="G22G23" to="G23F23" fromLane="0" toLane="0" via=":G23_3_0" dir="l" state="m"/>
    <connection from="G22H22" to="H22H21" fromLane="0" toLane="0" via=":H22_2_0" dir="r" state="M"/>
    <connection from="G22H22" to="H22I22" fromLane="0" toLane="0" via=":H22_3_0" dir="s" state="M"/>
    <connection from="G23F23" to="F23E23" fromLane="0" toLane="0" via=":F23_2_0" dir="s" state="m"/>
    <connection from="G23F23" to="F23F22" fromLane="0" toLane="0" via=":F23_3_0" dir="l" state="m"/>
    <connection from="G23G24" to="G24H24" fromLane="0" toLane="0" via=":G24_0_0" dir="r" state="M"/>
    <connection from="G23G24" to="G24G25" fromLane="0" toLane="0" via=":G24_1_0" dir="s" state="M"/>
    <connection from="G24G25" to="G25G26" fromLane="0" toLane="0" via=":G25_2_0" dir="s" state="m"/>
    <connection from="G24G25" to="G25F25" fromLane="0" toLane="0" via=":G25_3_0" dir="l" state="m"/>
    <connection from="G24H24" to="H24H23" fromLane="0" toLane="0" via=":H24_2_0" dir="r" state="M"/>
    <connection from="G24H24" to="H24I24" fromLane="0" toLane="0" via=":H24_3_0" dir="s" state="M"/>
    <connection from="G25F25" to="F25E25" fromLane="0" toLane="0" via=":F25_2_0" dir="s" state="m"/>
    <connection from="G25F25" to="F25F24" fromLane="0" toLane="0" via=":F25_3_0" dir="l" state="m"/>
    <connection from="G25G26" to="G26H26" fromLane="0" toLane="0" via=":G26_0_0" dir="r" state="M"/>
    <connection from="G25G26" to="G26G27" fromLane="0" toLane="0" via=":G26_1_0" dir="s" state="M"/>
    <connection from="G26G27" to="G27G28" fromLane="0" toLane="0" via=":G27_2_0" dir="s" state="m"/>
    <connection from="G26G27" to="G27F27" fromLane="0" toLane="0" via=":G27_3_0" dir="l" state="m"/>
    <connection from="G26H26" to="H26H25" fromLane="0" toLane="0" via=":H26_2_0" dir="r" state="M"/>
    <connection from="G26H26" to="H26I26" fromLane="0" toLane="0" via=":H26_3_0" dir="s" state="M"/>
    <connection from="G27F27" to="F27E27" fromLane="0" toLane="0" via=":F27_2_0" dir="s" state="m"/>
    <connection from="G27F27" to="F27F26" fromLane="0" toLane="0" via=":F27_3_0" dir="l" state="m"/>
    <connection from="G27G28" to="G28H28" fromLane="0" toLane="0" via=":G28_0_0" dir="r" state="M"/>
    <connection from="G27G28" to="G28G29" fromLane="0" toLane="0" via=":G28_1_0" dir="s" state="M"/>
    <connection from="G28G29" to="G29G30" fromLane="0" toLane="0" via=":G29_2_0" dir="s" state="m"/>
    <connection from="G28G29" to="G29F29" fromLane="0" toLane="0" via=":G29_3_0" dir="l" state="m"/>
    <connection from="G28H28" to="H28H27" fromLane="0" toLane="0" via=":H28_2_0" dir="r" state="M"/>
    <connection from="G28H28" to="H28I28" fromLane="0" toLane="0" via=":H28_3_0" dir="s" state="M"/>
    <connection from="G29F29" to="F29E29" fromLane="0" toLane="0" via=":F29_2_0" dir="s" state="m"/>
    <connection from="G29F29" to="F29F28" fromLane="0" toLane="0" via=":F29_3_0" dir="l" state="m"/>
    <connection from="G29G30" to="G30H30" fromLane="0" toLane="0" via=":G30_1_0" dir="r" state="m"/>
    <connection from="G29G30" to="G30F30" fromLane="0" toLane="0" via=":G30_2_0" dir="l" state="m"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_2_0" dir="s" state="m"/>
    <connection from="G2G3" to="G3F3" fromLane="0" toLane="0" via=":G3_3_0" dir="l" state="m"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_2_0" dir="r" state="M"/>
    <connection from="G2H2" to="H2I2" fromLane="0" toLane="0" via=":H2_3_0" dir="s" state="M"/>
    <connection from="G30F30" to="F30E30" fromLane="0" toLane="0" via=":F30_0_0" dir="s" state="M"/>
    <connection from="G30F30" to="F30F29" fromLane="0" toLane="0" via=":F30_1_0" dir="l" state="m"/>
    <connection from="G30H30" to="H30H29" fromLane="0" toLane="0" via=":H30_2_0" dir="r" state="M"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_2_0" dir="s" state="m"/>
    <connection from="G3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_3_0" dir="l" state="m"/>
    <connection from="G3G4" to="G4H4" fromLane="0" toLane="0" via=":G4_0_0" dir="r" state="M"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_1_0" dir="s" state="M"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_2_0" dir="s" state="m"/>
    <connection from="G4G5" to="G5F5" fromLane="0" toLane="0" via=":G5_3_0" dir="l" state="m"/>
    <connection from="G4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_2_0" dir="r" state="M"/>
    <connection from="G4H4" to="H4I4" fromLane="0" toLane="0" via=":H4_3_0" dir="s" state="M"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_2_0" dir="s" state="m"/>
    <connection from="G5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_3_0" dir="l" state="m"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_0_0" dir="r" state="M"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_1_0" dir="s" state="M"/>
    <connection from="G6G7" to="G7G8" fromLane="0" toLane="0" via=":G7_2_0" dir="s" state="m"/>
    <connection from="G6G7" to="G7F7" fromLane="0" toLane="0" via=":G7_3_0" dir="l" state="m"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_2_0" dir="r" state="M"/>
    <connection from="G6H6" to="H6I6" fromLane="0" toLane="0" via=":H6_3_0" dir="s" state="M"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_2_0" dir="s" state="m"/>
    <connection from="G7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_3_0" dir="l" state="m"/>
    <connection from="G7G8" to="G8H8" fromLane="0" toLane="0" via=":G8_0_0" dir="r" state="M"/>
    <connection from="G7G8" to="G8G9" fromLane="0" toLane="0" via=":G8_1_0" dir="s" state="M"/>
    <connection from="G8G9" to="G9G10" fromLane="0" toLane="0" via=":G9_2_0" dir="s" state="m"/>
    <connection from="G8G9" to="G9F9" fromLane="0" toLane="0" via=":G9_3_0" dir="l" state="m"/>
    <connection from="G8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_2_0" dir="r" state="M"/>
    <connection from="G8H8" to="H8I8" fromLane="0" toLane="0" via=":H8_3_0" dir="s" state="M"/>
    <connection from="G9F9" to="F9E9" fromLane="0" toLane="0" via=":F9_2_0" dir="s" state="m"/>
    <connection from="G9F9" to="F9F8" fromLane="0" toLane="0" via=":F9_3_0" dir="l" state="m"/>
    <connection from="G9G10" to="G10H10" fromLane="0" toLane="0" via=":G10_2_0" dir="r" state="m"/>
    <connection from="G9G10" to="G10G11" fromLane="0" toLane="0" via=":G10_3_0" dir="s" state="m"/>
    <connection from="G9G10" to="G10F10" fromLane="0" toLane="0" via=":G10_4_0" dir="l" state="m"/>
    <connection from="H0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_0_0" dir="r" state="M"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_1_0" dir="s" state="M"/>
    <connection from="H0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_0_0" dir="l" state="M"/>
    <connection from="H10G10" to="G10G11" fromLane="0" toLane="0" via=":G10_0_0" dir="r" state="M"/>
    <connection from="H10G10" to="G10F10" fromLane="0" toLane="0" via=":G10_1_0" dir="s" state="M"/>
    <connection from="H10H9" to="H9G9" fromLane="0" toLane="0" via=":H9_0_0" dir="r" state="M"/>
    <connection from="H10H9" to="H9H8" fromLane="0" toLane="0" via=":H9_1_0" dir="s" state="M"/>
    <connection from="H10I10" to="I10I11" fromLane="0" toLane="0" via=":I10_2_0" dir="l" state="m"/>
    <connection from="H11G11" to="G11G12" fromLane="0" toLane="0" via=":G11_0_0" dir="r" state="M"/>
    <connection from="H11G11" to="G11F11" fromLane="0" toLane="0" via=":G11_1_0" dir="s" state="M"/>
    <connection from="H11H10" to="H10G10" fromLane="0" toLane="0" via=":H10_0_0" dir="r" state="m"/>
    <connection from="H11H10" to="H10H9" fromLane="0" toLane="0" via=":H10_1_0" dir="s" state="m"/>
    <connection from="H11H10" to="H10I10" fromLane="0" toLane="0" via=":H10_2_0" dir="l" state="m"/>
    <connection from="H12H11" to="H11G11" fromLane="0" toLane="0" via=":H11_0_0" dir="r" state="M"/>
    <connection from="H12H11" to="H11H10" fromLane="0" toLane="0" via=":H11_1_0" dir="s" state="M"/>
    <connection from="H12I12" to="I12I13" fromLane="0" toLane="0" via=":I12_1_0" dir="l" state="m"/>
    <connection from="H13G13" to="G13G14" fromLane="0" toLane="0" via=":G13_0_0" dir="r" state="M"/>
    <connection from="H13G13" to="G13F13" fromLane="0" toLane="0" via=":G13_1_0" dir="s" state="M"/>
    <connection from="H13H12" to="H12H11" fromLane="0" toLane="0" via=":H12_0_0" dir="s" state="m"/>
    <connection from="H13H12" to="H12I12" fromLane="0" toLane="0" via=":H12_1_0" dir="l" state="m"/>
    <connection from="H14H13" to="H13G13" fromLane="0" toLane="0" via=":H13_0_0" dir="r" state="M"/>
    <connection from="H14H13" to="H13H12" fromLane="0" toLane="0" via=":H13_1_0" dir="s" state="M"/>
    <connection from="H14I14" to="I14I15" fromLane="0" toLane="0" via=":I14_1_0" dir="l" state="m"/>
    <connection from="H15G15" to="G15G16" fromLane="0" toLane="0" via=":G15_0_0" dir="r" state="M"/>
    <connection from="H15G15" to="G15F15" fromLane="0" toLane="0" via=":G15_1_0" dir="s" state="M"/>
    <connection from="H15H14" to="H14H13" fromLane="0" toLane="0" via=":H14_0_0" dir="s" state="m"/>
    <connection from="H15H14" to="H14I14" fromLane="0" toLane="0" via=":H14_1_0" dir="l" state="m"/>
    <connection from="H16H15" to="H15G15" fromLane="0" toLane="0" via=":H15_0_0" dir="r" state="M"/>
    <connection from="H16H15" to="H15H14" fromLane="0" toLane="0" via=":H15_1_0" dir="s" state="M"/>
    <connection from="H16I16" to="I16I17" fromLane="0" toLane="0" via=":I16_1_0" dir="l" state="m"/>
    <connection from="H17G17" to="G17G18" fromLane="0" toLane="0" via=":G17_0_0" dir="r" state="M"/>
    <connection from="H17G17" to="G17F17" fromLane="0" toLane="0" via=":G17_1_0" dir="s" state="M"/>
    <connection from="H17H16" to="H16H15" fromLane="0" toLane="0" via=":H16_0_0" dir="s" state="m"/>
    <connection from="H17H16" to="H16I16" fromLane="0" toLane="0" via=":H16_1_0" dir="l" state="m"/>
    <connection from="H18H17" to="H17G17" fromLane="0" toLane="0" via=":H17_0_0" dir="r" state="M"/>
    <connection from="H18H17" to="H17H16" fromLane="0" toLane="0" via=":H17_1_0" dir="s" state="M"/>
    <connection from="H18I18" to="I18I19" fromLane="0" toLane="0" via=":I18_1_0" dir="l" state="m"/>
    <connection from="H19G19" to="G19G20" fromLane="0" toLane="0" via=":G19_0_0" dir="r" state="M"/>
    <connection from="H19G19" to="G19F19" fromLane="0" toLane="0" via=":G19_1_0" dir="s" state="M"/>
    <connection from="H19H18" to="H18H17" fromLane="0" toLane="0" via=":H18_0_0" dir="s" state="m"/>
    <connection from="H19H18" to="H18I18" fromLane="0" toLane="0" via=":H18_1_0" dir="l" state="m"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_0_0" dir="r" state="M"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="0" via=":G1_1_0" dir="s" state="M"/>
    <connection from="H1H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" dir="r" state="M"/>
    <connection from="H1H0" to="H0I0" fromLane="0" toLane="0" via=":H0_1_0" dir="l" state="m"/>
    <connection from="H20G20" to="G20G21" fromLane="0" toLane="0" via=":G20_0_0" dir="r" state="M"/>
    <connection from="H20G20" to="G20F20" fromLane="0" toLane="0" via=":G20_1_0" dir="s" state="M"/>
    <connection from="H20H19" to="H19G19" fromLane="0" toLane="0" via=":H19_0_0" dir="r" state="M"/>
    <connection from="H20H19" to="H19H18" fromLane="0" toLane="0" via=":H19_1_0" dir="s" state="M"/>
    <connection from="H20I20" to="I20I21" fromLane="0" toLane="0" via=":I20_2_0" dir="l" state="m"/>
    <connection from="H21G21" to="G21G22" fromLane="0" toLane="0" via=":G21_0_0" dir="r" state="M"/>
    <connection from="H21G21" to="G21F21" fromLane="0" toLane="0" via=":G21_1_0" dir="s" state="M"/>
    <connection from="H21H20" to="H20G20" fromLane="0" toLane="0" via=":H20_0_0" dir="r" state="m"/>
    <connection from="H21H20" to="H20H19" fromLane="0" toLane="0" via=":H20_1_0" dir="s" state="m"/>
    <connection from="H21H20" to="H20I20" fromLane="0" toLane="0" via=":H20_2_0" dir="l" state="m"/>
    <connection from="H22H21" to="H21G21" fromLane="0" toLane="0" via=":H21_0_0" dir="r" state="M"/>
    <connection from="H22H21" to="H21H20" fromLane="0" toLane="0" via=":H21_1_0" dir="s" state="M"/>
    <connection from="H22I22" to="I22I23" fromLane="0" toLane="0" via=":I22_1_0" dir="l" state="m"/>
    <connection from="H23G23" to="G23G24" fromLane="0" toLane="0" via=":G23_0_0" dir="r" state="M"/>
    <connection from="H23G23" to="G23F23" fromLane="0" toLane="0" via=":G23_1_0" dir="s" state="M"/>
    <connection from="H23H22" to="H22H21" fromLane="0" toLane="0" via=":H22_0_0" dir="s" state="m"/>
    <connection from="H23H22" to="H22I22" fromLane="0" toLane="0" via=":H22_1_0" dir="l" state="m"/>
    <connection from="H24H23" to="H23G23" fromLane="0" toLane="0" via=":H23_0_0" dir="r" state="M"/>
    <connection from="H24H23" to="H23H22" fromLane="0" toLane="0" via=":H23_1_0" dir="s" state="M"/>
    <connection from="H24I24" to="I24I25" fromLane="0" toLane="0" via=":I24_1_0" dir="l" state="m"/>
    <connection from="H25G25" to="G25G26" fromLane="0" toLane="0" via=":G25_0_0" dir="r" state="M"/>
    <connection from="H25G25" to="G25F25" fromLane="0" toLane="0" via=":G25_1_0" dir="s" state="M"/>
    <connection from="H25H24" to="H24H23" fromLane="0" toLane="0" via=":H24_0_0" dir="s" state="m"/>
    <connection from="H25H24" to="H24I24" fromLane="0" toLane="0" via=":H24_1_0" dir="l" state="m"/>
    <connection from="H26H25" to="H25G25" fromLane="0" toLane="0" via=":H25_0_0" dir="r" state="M"/>
    <connection from="H26H25" to="H25H24" fromLane="0" toLane="0" via=":H25_1_0" dir="s" state="M"/>
    <connection from="H26I26" to="I26I27" fromLane="0" toLane="0" via=":I26_1_0" dir="l" state="m"/>
    <connection from="H27G27" to="G27G28" fromLane="0" toLane="0" via=":G27_0_0" dir="r" state="M"/>
    <connection from="H27G27" to="G27F27" fromLane="0" toLane="0" via=":G27_1_0" dir="s" state="M"/>
    <connection from="H27H26" to="H26H25" fromLane="0" toLane="0" via=":H26_0_0" dir="s" state="m"/>
    <connection from="H27H26" to="H26I26" fromLane="0" toLane="0" via=":H26_1_0" dir="l" state="m"/>
    <connection from="H28H27" to="H27G27" fromLane="0" toLane="0" via=":H27_0_0" dir="r" state="M"/>
    <connection from="H28H27" to="H27H26" fromLane="0" toLane="0" via=":H27_1_0" dir="s" state="M"/>
    <connection from="H28I28" to="I28I29" fromLane="0" toLane="0" via=":I28_1_0" dir="l" state="m"/>
    <connection from="H29G29" to="G29G30" fromLane="0" toLane="0" via=":G29_0_0" dir="r" state="M"/>
    <connection from="H29G29" to="G29F29" fromLane="0" toLane="0" via=":G29_1_0" dir="s" state="M"/>
    <connection from="H29H28" to="H28H27" fromLane="0" toLane="0" via=":H28_0_0" dir="s" state="m"/>
    <connection from="H29H28" to="H28I28" fromLane="0" toLane="0" via=":H28_1_0" dir="l" state="m"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" dir="r" state="M"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_1_0" dir="s" state="M"/>
    <connection from="H2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_1_0" dir="l" state="m"/>
    <connection from="H30G30" to="G30F30" fromLane="0" toLane="0" via=":G30_0_0" dir="s" state="M"/>
    <connection from="H30H29" to="H29G29" fromLane="0" toLane="0" via=":H29_0_0" dir="r" state="M"/>
    <connection from="H30H29" to="H29H28" fromLane="0" toLane="0" via=":H29_1_0" dir="s" state="M"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_0_0" dir="r" state="M"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="0" via=":G3_1_0" dir="s" state="M"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_0_0" dir="s" state="m"/>
    <connection from="H3H2" to="H2I2" fromLane="0" toLane="0" via=":H2_1_0" dir="l" state="m"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" dir="r" state="M"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_1_0" dir="s" state="M"/>
    <connection from="H4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_1_0" dir="l" state="m"/>
    <connection from="H5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_0_0" dir="r" state="M"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_1_0" dir="s" state="M"/>
    <connection from="H5H4" to="H4H3" fromLane="0" toLane="0" via=":H4_0_0" dir="s" state="m"/>
    <connection from="H5H4" to="H4I4" fromLane="0" toLane="0" via=":H4_1_0" dir="l" state="m"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" dir="r" state="M"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_1_0" dir="s" state="M"/>
    <connection from="H6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_1_0" dir="l" state="m"/>
    <connection from="H7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_0_0" dir="r" state="M"/>
    <connection from="H7G7" to="G7F7" fromLane="0" toLane="0" via=":G7_1_0" dir="s" state="M"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_0_0" dir="s" state="m"/>
    <connection from="H7H6" to="H6I6" fromLane="0" toLane="0" via=":H6_1_0" dir="l" state="m"/>
    <connection from="H8H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" dir="r" state="M"/>
    <connection from="H8H7" to="H7H6" fromLane="0" toLane="0" via=":H7_1_0" dir="s" state="M"/>
    <connection from="H8I8" to="I8I9" fromLane="0" toLane="0" via=":I8_1_0" dir="l" state="m"/>
    <connection from="H9G9" to="G9G10" fromLane="0" toLane="0" via=":G9_0_0" dir="r" state="M"/>
    <connection from="H9G9" to="G9F9" fromLane="0" toLane="0" via=":G9_1_0" dir="s" state="M"/>
    <connection from="H9H8" to="H8H7" fromLane="0" toLane="0" via=":H8_0_0" dir="s" state="m"/>
    <connection from="H9H8" to="H8I8" fromLane="0" toLane="0" via=":H8_1_0" dir="l" state="m"/>
    <connection from="I0I1" to="I1I2" fromLane="0" toLane="0" via=":I1_0_0" dir="s" state="M"/>
    <connection from="I0I1" to="I1H1" fromLane="0" toLane="0" via=":I1_1_0" dir="l" state="M"/>
    <connection from="I10H10" to="H10G10" fromLane="0" toLane="0" via=":H10_3_0" dir="s" state="M"/>
    <connection from="I10H10" to="H10H9" fromLane="0" toLane="0" via=":H10_4_0" dir="l" state="m"/>
    <connection from="I10I11" to="I11I12" fromLane="0" toLane="0" via=":I11_0_0" dir="s" state="M"/>
    <connection from="I10I11" to="I11H11" fromLane="0" toLane="0" via=":I11_1_0" dir="l" state="M"/>
    <connection from="I11H11" to="H11G11" fromLane="0" toLane="0" via=":H11_2_0" dir="s" state="m"/>
    <connection from="I11H11" to="H11H10" fromLane="0" toLane="0" via=":H11_3_0" dir="l" state="m"/>
    <connection from="I11I12" to="I12I13" fromLane="0" toLane="0" via=":I12_0_0" dir="s" state="M"/>
    <connection from="I12I13" to="I13I14" fromLane="0" toLane="0" via=":I13_0_0" dir="s" state="M"/>
    <connection from="I12I13" to="I13H13" fromLane="0" toLane="0" via=":I13_1_0" dir="l" state="M"/>
    <connection from="I13H13" to="H13G13" fromLane="0" toLane="0" via=":H13_2_0" dir="s" state="m"/>
    <connection from="I13H13" to="H13H12" fromLane="0" toLane="0" via=":H13_3_0" dir="l" state="m"/>
    <connection from="I13I14" to="I14I15" fromLane="0" toLane="0" via=":I14_0_0" dir="s" state="M"/>
    <connection from="I14I15" to="I15I16" fromLane="0" toLane="0" via=":I15_0_0" dir="s" state="M"/>
    <connection from="I14I15" to="I15H15" fromLane="0" toLane="0" via=":I15_1_0" dir="l" state="M"/>
    <connection from="I15H15" to="H15G15" fromLane="0" toLane="0" via=":H15_2_0" dir="s" state="m"/>
    <connection from="I15H15" to="H15H14" fromLane="0" toLane="0" via=":H15_3_0" dir="l" state="m"/>
    <connection from="I15I16" to="I16I17" fromLane="0" toLane="0" via=":I16_0_0" dir="s" state="M"/>
    <connection from="I16I17" to="I17I18" fromLane="0" toLane="0" via=":I17_0_0" dir="s" state="M"/>
    <connection from="I16I17" to="I17H17" fromLane="0" toLane="0" via=":I17_1_0" dir="l" state="M"/>
    <connection from="I17H17" to="H17G17" fromLane="0" toLane="0" via=":H17_2_0" dir="s" state="m"/>
    <connection from="I17H17" to="H17H16" fromLane="0" toLane="0" via=":H17_3_0" dir="l" state="m"/>
    <connection from="I17I18" to="I18I19" fromLane="0" toLane="0" via=":I18_0_0" dir="s" state="M"/>
    <connection from="I18I19" to="I19I20" fromLane="0" toLane="0" via=":I19_0_0" dir="s" state="M"/>
    <connection from="I18I19" to="I19H19" fromLane="0" toLane="0" via=":I19_1_0" dir="l" state="M"/>
    <connection from="I19H19" to="H19G19" fromLane="0" toLane="0" via=":H19_2_0" dir="s" state="m"/>
    <connection from="I19H19" to="H19H18" fromLane="0" toLane="0" via=":H19_3_0" dir="l" state="m"/>
    <connection from="I19I20" to="I20I21" fromLane="0" toLane="0" via=":I20_0_0" dir="s" state="M"/>
    <connection from="I19I20" to="I20H20" fromLane="0" toLane="0" via=":I20_1_0" dir="l" state="M"/>
    <connection from="I1H1" to="H1G1" fromLane="0" toLane="0" via=":H1_2_0" dir="s" state="m"/>
    <connection from="I1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_3_0" dir="l" state="m"/>
    <connection from="I1I2" to="I2I3" fromLane="0" toLane="0" via=":I2_0_0" dir="s" state="M"/>
    <connection from="I20H20" to="H20G20" fromLane="0" toLane="0" via=":H20_3_0" dir="s" state="M"/>
    <connection from="I20H20" to="H20H19" fromLane="0" toLane="0" via=":H20_4_0" dir="l" state="m"/>
    <connection from="I20I21" to="I21I22" fromLane="0" toLane="0" via=":I21_0_0" dir="s" state="M"/>
    <connection from="I20I21" to="I21H21" fromLane="0" toLane="0" via=":I21_1_0" dir="l" state="M"/>
    <connection from="I21H21" to="H21G21" fromLane="0" toLane="0" via=":H21_2_0" dir="s" state="m"/>
    <connection from="I21H21" to="H21H20" fromLane="0" toLane="0" via=":H21_3_0" dir="l" state="m"/>
    <connection from="I21I22" to="I22I23" fromLane="0" toLane="0" via=":I22_0_0" dir="s" state="M"/>
    <connection from="I22I23" to="I23I24" fromLane="0" toLane="0" via=":I23_0_0" dir="s" state="M"/>
    <connection from="I22I23" to="I23H23" fromLane="0" toLane="0" via=":I23_1_0" dir="l" state="M"/>
    <connection from="I23H23" to="H23G23" fromLane="0" toLane="0" via=":H23_2_0" dir="s" state="m"/>
    <connection from="I23H23" to="H23H22" fromLane="0" toLane="0" via=":H23_3_0" dir="l" state="m"/>
    <connection from="I23I24" to="I24I25" fromLane="0" toLane="0" via=":I24_0_0" dir="s" state="M"/>
    <connection from="I24I25" to="I25I26" fromLane="0" toLane="0" via=":I25_0_0" dir="s" state="M"/>
    <connection from="I24I25" to="I25H25" fromLane="0" toLane="0" via=":I25_1_0" dir="l" state="M"/>
    <connection from="I25H25" to="H25G25" fromLane="0" toLane="0" via=":H25_2_0" dir="s" state="m"/>
    <connection from="I25H25" to="H25H24" fromLane="0" toLane="0" via=":H25_3_0" dir="l" state="m"/>
    <connection from="I25I26" to="I26I27" fromLane="0" toLane="0" via=":I26_0_0" dir="s" state="M"/>
    <connection from="I26I27" to="I27I28" fromLane="0" toLane="0" via=":I27_0_0" dir="s" state="M"/>
    <connection from="I26I27" to="I27H27" fromLane="0" toLane="0" via=":I27_1_0" dir="l" state="M"/>
    <connection from="I27H27" to="H27G27" fromLane="0" toLane="0" via=":H27_2_0" dir="s" state="m"/>
    <connection from="I27H27" to="H27H26" fromLane="0" toLane="0" via=":H27_3_0" dir="l" state="m"/>
    <connection from="I27I28" to="I28I29" fromLane="0" toLane="0" via=":I28_0_0" dir="s" state="M"/>
    <connection from="I28I29" to="I29I30" fromLane="0" toLane="0" via=":I29_0_0" dir="s" state="M"/>
    <connection from="I28I29" to="I29H29" fromLane="0" toLane="0" via=":I29_1_0" dir="l" state="M"/>
    <connection from="I29H29" to="H29G29" fromLane="0" toLane="0" via=":H29_2_0" dir="s" state="m"/>
    <connection from="I29H29" to="H29H28" fromLane="0" toLane="0" via=":H29_3_0" dir="l" state="m"/>
    <connection from="I29I30" to="I30H30" fromLane="0" toLane="0" via=":I30_0_0" dir="l" state="M"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="0" via=":I3_0_0" dir="s" state="M"/>
    <connection from="I2I3" to="I3H3" fromLane="0" toLane="0" via=":I3_1_0" dir="l" state="M"/>
    <connection from="I30H30" to="H30G30" fromLane="0" toLane="0" via=":H30_0_0" dir="s" state="M"/>
    <connection from="I30H30" to="H30H29" fromLane="0" toLane="0" via=":H30_1_0" dir="l" state="m"/>
    <connection from="I3H3" to="H3G3" fromLane="0" toLane="0" via=":H3_2_0" dir="s" state="m"/>
    <connection from="I3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_3_0" dir="l" state="m"/>
    <connection from="I3I4" to="I4I5" fromLane="0" toLane="0" via=":I4_0_0" dir="s" state="M"/>
    <connection from="I4I5" to="I5I6" fromLane="0" toLane="0" via=":I5_0_0" dir="s" state="M"/>
    <connection from="I4I5" to="I5H5" fromLane="0" toLane="0" via=":I5_1_0" dir="l" state="M"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="0" via=":H5_2_0" dir="s" state="m"/>
    <connection from="I5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_3_0" dir="l" state="m"/>
    <connection from="I5I6" to="I6I7" fromLane="0" toLane="0" via=":I6_0_0" dir="s" state="M"/>
    <connection from="I6I7" to="I7I8" fromLane="0" toLane="0" via=":I7_0_0" dir="s" state="M"/>
    <connection from="I6I7" to="I7H7" fromLane="0" toLane="0" via=":I7_1_0" dir="l" state="M"/>
    <connection from="I7H7" to="H7G7" fromLane="0" toLane="0" via=":H7_2_0" dir="s" state="m"/>
    <connection from="I7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_3_0" dir="l" state="m"/>
    <connection from="I7I8" to="I8I9" fromLane="0" toLane="0" via=":I8_0_0" dir="s" state="M"/>
    <connection from="I8I9" to="I9I10" fromLane="0" toLane="0" via=":I9_0_0" dir="s" state="M"/>
    <connection from="I8I9" to="I9H9" fromLane="0" toLane="0" via=":I9_1_0" dir="l" state="M"/>
    <connection from="I9H9" to="H9G9" fromLane="0" toLane="0" via=":H9_2_0" dir="s" state="m"/>
    <connection from="I9H9" to="H9H8" fromLane="0" toLane="0" via=":H9_3_0" dir="l" state="m"/>
    <connection from="I9I10" to="I10I11" fromLane="0" toLane="0" via=":I10_0_0" dir="s" state="M"/>
    <connection from="I9I10" to="I10H10" fromLane="0" toLane="0" via=":I10_1_0" dir="l" state="M"/>

    <connection from=":A0_0" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A10_0" to="A10A11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A10_1" to="A10B10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A10_2" to="A10A11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A11_0" to="A11A12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A11_1" to="A11A12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A12_0" to="A12B12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A12_1" to="A12A13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A13_0" to="A13A14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A13_1" to="A13A14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A14_0" to="A14B14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A14_1" to="A14A15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A15_0" to="A15A16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A15_1" to="A15A16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A16_0" to="A16B16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A16_1" to="A16A17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A17_0" to="A17A18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A17_1" to="A17A18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A18_0" to="A18B18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A18_1" to="A18A19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A19_0" to="A19A20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A19_1" to="A19A20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A20_0" to="A20A21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A20_1" to="A20B20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A20_2" to="A20A21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A21_0" to="A21A22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A21_1" to="A21A22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A22_0" to="A22B22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A22_1" to="A22A23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A23_0" to="A23A24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A23_1" to="A23A24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A24_0" to="A24B24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A24_1" to="A24A25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A25_0" to="A25A26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A25_1" to="A25A26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A26_0" to="A26B26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A26_1" to="A26A27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A27_0" to="A27A28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A27_1" to="A27A28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A28_0" to="A28B28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A28_1" to="A28A29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A29_0" to="A29A30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A29_1" to="A29A30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A30_0" to="A30B30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_0" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_1" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_1" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_1" to="A7A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_0" to="A8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_1" to="A8A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A9_0" to="A9A10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A9_1" to="A9A10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B0" fromLane="0" toLane="0" via=":B1_4_0" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B10_0" to="B10A10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B10_1" to="B10B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B10_2" to="B10C10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B10_3" to="B10A10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B10_4" to="B10B9" fromLane="0" toLane="0" via=":B10_7_0" dir="l" state="m"/>
    <connection from=":B10_7" to="B10B9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B10_5" to="B10B9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B10_6" to="B10C10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B11_0" to="B11A11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B11_1" to="B11B10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B11_2" to="B11A11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B11_3" to="B11B10" fromLane="0" toLane="0" via=":B11_4_0" dir="l" state="m"/>
    <connection from=":B11_4" to="B11B10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B12_0" to="B12B11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B12_1" to="B12C12" fromLane="0" toLane="0" via=":B12_4_0" dir="l" state="m"/>
    <connection from=":B12_4" to="B12C12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B12_2" to="B12B11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B12_3" to="B12C12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B13_0" to="B13A13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B13_1" to="B13B12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B13_2" to="B13A13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B13_3" to="B13B12" fromLane="0" toLane="0" via=":B13_4_0" dir="l" state="m"/>
    <connection from=":B13_4" to="B13B12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B14_0" to="B14B13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B14_1" to="B14C14" fromLane="0" toLane="0" via=":B14_4_0" dir="l" state="m"/>
    <connection from=":B14_4" to="B14C14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B14_2" to="B14B13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B14_3" to="B14C14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B15_0" to="B15A15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B15_1" to="B15B14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B15_2" to="B15A15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B15_3" to="B15B14" fromLane="0" toLane="0" via=":B15_4_0" dir="l" state="m"/>
    <connection from=":B15_4" to="B15B14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B16_0" to="B16B15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B16_1" to="B16C16" fromLane="0" toLane="0" via=":B16_4_0" dir="l" state="m"/>
    <connection from=":B16_4" to="B16C16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B16_2" to="B16B15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B16_3" to="B16C16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B17_0" to="B17A17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B17_1" to="B17B16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B17_2" to="B17A17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B17_3" to="B17B16" fromLane="0" toLane="0" via=":B17_4_0" dir="l" state="m"/>
    <connection from=":B17_4" to="B17B16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B18_0" to="B18B17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B18_1" to="B18C18" fromLane="0" toLane="0" via=":B18_4_0" dir="l" state="m"/>
    <connection from=":B18_4" to="B18C18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B18_2" to="B18B17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B18_3" to="B18C18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B19_0" to="B19A19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B19_1" to="B19B18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B19_2" to="B19A19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B19_3" to="B19B18" fromLane="0" toLane="0" via=":B19_4_0" dir="l" state="m"/>
    <connection from=":B19_4" to="B19B18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" dir="l" state="m"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B20_0" to="B20A20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B20_1" to="B20B19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B20_2" to="B20C20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B20_3" to="B20A20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B20_4" to="B20B19" fromLane="0" toLane="0" via=":B20_7_0" dir="l" state="m"/>
    <connection from=":B20_7" to="B20B19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B20_5" to="B20B19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B20_6" to="B20C20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B21_0" to="B21A21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B21_1" to="B21B20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B21_2" to="B21A21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B21_3" to="B21B20" fromLane="0" toLane="0" via=":B21_4_0" dir="l" state="m"/>
    <connection from=":B21_4" to="B21B20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B22_0" to="B22B21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B22_1" to="B22C22" fromLane="0" toLane="0" via=":B22_4_0" dir="l" state="m"/>
    <connection from=":B22_4" to="B22C22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B22_2" to="B22B21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B22_3" to="B22C22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B23_0" to="B23A23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B23_1" to="B23B22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B23_2" to="B23A23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B23_3" to="B23B22" fromLane="0" toLane="0" via=":B23_4_0" dir="l" state="m"/>
    <connection from=":B23_4" to="B23B22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B24_0" to="B24B23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B24_1" to="B24C24" fromLane="0" toLane="0" via=":B24_4_0" dir="l" state="m"/>
    <connection from=":B24_4" to="B24C24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B24_2" to="B24B23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B24_3" to="B24C24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B25_0" to="B25A25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B25_1" to="B25B24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B25_2" to="B25A25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B25_3" to="B25B24" fromLane="0" toLane="0" via=":B25_4_0" dir="l" state="m"/>
    <connection from=":B25_4" to="B25B24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B26_0" to="B26B25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B26_1" to="B26C26" fromLane="0" toLane="0" via=":B26_4_0" dir="l" state="m"/>
    <connection from=":B26_4" to="B26C26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B26_2" to="B26B25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B26_3" to="B26C26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B27_0" to="B27A27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B27_1" to="B27B26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B27_2" to="B27A27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B27_3" to="B27B26" fromLane="0" toLane="0" via=":B27_4_0" dir="l" state="m"/>
    <connection from=":B27_4" to="B27B26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B28_0" to="B28B27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B28_1" to="B28C28" fromLane="0" toLane="0" via=":B28_4_0" dir="l" state="m"/>
    <connection from=":B28_4" to="B28C28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B28_2" to="B28B27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B28_3" to="B28C28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B29_0" to="B29A29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B29_1" to="B29B28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B29_2" to="B29A29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B29_3" to="B29B28" fromLane="0" toLane="0" via=":B29_4_0" dir="l" state="m"/>
    <connection from=":B29_4" to="B29B28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" dir="l" state="m"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B30_0" to="B30B29" fromLane="0" toLane="0" via=":B30_3_0" dir="l" state="m"/>
    <connection from=":B30_3" to="B30B29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B30_1" to="B30B29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B30_2" to="B30C30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" dir="l" state="m"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="l" state="m"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6C6" fromLane="0" toLane="0" via=":B6_4_0" dir="l" state="m"/>
    <connection from=":B6_4" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_2" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_1" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_2" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_3" to="B7B6" fromLane="0" toLane="0" via=":B7_4_0" dir="l" state="m"/>
    <connection from=":B7_4" to="B7B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_0" to="B8B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_1" to="B8C8" fromLane="0" toLane="0" via=":B8_4_0" dir="l" state="m"/>
    <connection from=":B8_4" to="B8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_2" to="B8B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_3" to="B8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_0" to="B9A9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B9_1" to="B9B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_2" to="B9A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_3" to="B9B8" fromLane="0" toLane="0" via=":B9_4_0" dir="l" state="m"/>
    <connection from=":B9_4" to="B9B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_0" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" dir="l" state="m"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" dir="l" state="m"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C10_0" to="C10C11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C10_1" to="C10B10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C10_2" to="C10D10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C10_3" to="C10C11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C10_4" to="C10B10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C10_5" to="C10D10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C10_6" to="C10C11" fromLane="0" toLane="0" via=":C10_7_0" dir="l" state="m"/>
    <connection from=":C10_7" to="C10C11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C11_0" to="C11C12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C11_1" to="C11B11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C11_2" to="C11C12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C11_3" to="C11B11" fromLane="0" toLane="0" via=":C11_4_0" dir="l" state="m"/>
    <connection from=":C11_4" to="C11B11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C12_0" to="C12D12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C12_1" to="C12C13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C12_2" to="C12D12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C12_3" to="C12C13" fromLane="0" toLane="0" via=":C12_4_0" dir="l" state="m"/>
    <connection from=":C12_4" to="C12C13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C13_0" to="C13C14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C13_1" to="C13B13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C13_2" to="C13C14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C13_3" to="C13B13" fromLane="0" toLane="0" via=":C13_4_0" dir="l" state="m"/>
    <connection from=":C13_4" to="C13B13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C14_0" to="C14D14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C14_1" to="C14C15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C14_2" to="C14D14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C14_3" to="C14C15" fromLane="0" toLane="0" via=":C14_4_0" dir="l" state="m"/>
    <connection from=":C14_4" to="C14C15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C15_0" to="C15C16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C15_1" to="C15B15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C15_2" to="C15C16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C15_3" to="C15B15" fromLane="0" toLane="0" via=":C15_4_0" dir="l" state="m"/>
    <connection from=":C15_4" to="C15B15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C16_0" to="C16D16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C16_1" to="C16C17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C16_2" to="C16D16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C16_3" to="C16C17" fromLane="0" toLane="0" via=":C16_4_0" dir="l" state="m"/>
    <connection from=":C16_4" to="C16C17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C17_0" to="C17C18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C17_1" to="C17B17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C17_2" to="C17C18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C17_3" to="C17B17" fromLane="0" toLane="0" via=":C17_4_0" dir="l" state="m"/>
    <connection from=":C17_4" to="C17B17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C18_0" to="C18D18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C18_1" to="C18C19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C18_2" to="C18D18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C18_3" to="C18C19" fromLane="0" toLane="0" via=":C18_4_0" dir="l" state="m"/>
    <connection from=":C18_4" to="C18C19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C19_0" to="C19C20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C19_1" to="C19B19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C19_2" to="C19C20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C19_3" to="C19B19" fromLane="0" toLane="0" via=":C19_4_0" dir="l" state="m"/>
    <connection from=":C19_4" to="C19B19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C20_0" to="C20C21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C20_1" to="C20B20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C20_2" to="C20D20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C20_3" to="C20C21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C20_4" to="C20B20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C20_5" to="C20D20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C20_6" to="C20C21" fromLane="0" toLane="0" via=":C20_7_0" dir="l" state="m"/>
    <connection from=":C20_7" to="C20C21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C21_0" to="C21C22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C21_1" to="C21B21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C21_2" to="C21C22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C21_3" to="C21B21" fromLane="0" toLane="0" via=":C21_4_0" dir="l" state="m"/>
    <connection from=":C21_4" to="C21B21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C22_0" to="C22D22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C22_1" to="C22C23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C22_2" to="C22D22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C22_3" to="C22C23" fromLane="0" toLane="0" via=":C22_4_0" dir="l" state="m"/>
    <connection from=":C22_4" to="C22C23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C23_0" to="C23C24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C23_1" to="C23B23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C23_2" to="C23C24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C23_3" to="C23B23" fromLane="0" toLane="0" via=":C23_4_0" dir="l" state="m"/>
    <connection from=":C23_4" to="C23B23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C24_0" to="C24D24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C24_1" to="C24C25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C24_2" to="C24D24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C24_3" to="C24C25" fromLane="0" toLane="0" via=":C24_4_0" dir="l" state="m"/>
    <connection from=":C24_4" to="C24C25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C25_0" to="C25C26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C25_1" to="C25B25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C25_2" to="C25C26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C25_3" to="C25B25" fromLane="0" toLane="0" via=":C25_4_0" dir="l" state="m"/>
    <connection from=":C25_4" to="C25B25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C26_0" to="C26D26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C26_1" to="C26C27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C26_2" to="C26D26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C26_3" to="C26C27" fromLane="0" toLane="0" via=":C26_4_0" dir="l" state="m"/>
    <connection from=":C26_4" to="C26C27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C27_0" to="C27C28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C27_1" to="C27B27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C27_2" to="C27C28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C27_3" to="C27B27" fromLane="0" toLane="0" via=":C27_4_0" dir="l" state="m"/>
    <connection from=":C27_4" to="C27B27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C28_0" to="C28D28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C28_1" to="C28C29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C28_2" to="C28D28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C28_3" to="C28C29" fromLane="0" toLane="0" via=":C28_4_0" dir="l" state="m"/>
    <connection from=":C28_4" to="C28C29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C29_0" to="C29C30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C29_1" to="C29B29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C29_2" to="C29C30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C29_3" to="C29B29" fromLane="0" toLane="0" via=":C29_4_0" dir="l" state="m"/>
    <connection from=":C29_4" to="C29B29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" dir="l" state="m"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C30_0" to="C30B30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C30_1" to="C30D30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C30_2" to="C30B30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C30_3" to="C30D30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_3" to="C4C5" fromLane="0" toLane="0" via=":C4_4_0" dir="l" state="m"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_0" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_2" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_3" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" dir="l" state="m"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_0" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_3" to="C6C7" fromLane="0" toLane="0" via=":C6_4_0" dir="l" state="m"/>
    <connection from=":C6_4" to="C6C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_0" to="C7C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_1" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_2" to="C7C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_3" to="C7B7" fromLane="0" toLane="0" via=":C7_4_0" dir="l" state="m"/>
    <connection from=":C7_4" to="C7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_0" to="C8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_1" to="C8C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_2" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_3" to="C8C9" fromLane="0" toLane="0" via=":C8_4_0" dir="l" state="m"/>
    <connection from=":C8_4" to="C8C9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C9_0" to="C9C10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C9_1" to="C9B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_2" to="C9C10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_3" to="C9B9" fromLane="0" toLane="0" via=":C9_4_0" dir="l" state="m"/>
    <connection from=":C9_4" to="C9B9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D0" fromLane="0" toLane="0" via=":D1_4_0" dir="l" state="m"/>
    <connection from=":D1_4" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D10_0" to="D10C10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D10_1" to="D10D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D10_2" to="D10E10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D10_3" to="D10C10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D10_4" to="D10D9" fromLane="0" toLane="0" via=":D10_7_0" dir="l" state="m"/>
    <connection from=":D10_7" to="D10D9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D10_5" to="D10D9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D10_6" to="D10E10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D11_0" to="D11C11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D11_1" to="D11D10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D11_2" to="D11C11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D11_3" to="D11D10" fromLane="0" toLane="0" via=":D11_4_0" dir="l" state="m"/>
    <connection from=":D11_4" to="D11D10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D12_0" to="D12D11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D12_1" to="D12E12" fromLane="0" toLane="0" via=":D12_4_0" dir="l" state="m"/>
    <connection from=":D12_4" to="D12E12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D12_2" to="D12D11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D12_3" to="D12E12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D13_0" to="D13C13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D13_1" to="D13D12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D13_2" to="D13C13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D13_3" to="D13D12" fromLane="0" toLane="0" via=":D13_4_0" dir="l" state="m"/>
    <connection from=":D13_4" to="D13D12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D14_0" to="D14D13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D14_1" to="D14E14" fromLane="0" toLane="0" via=":D14_4_0" dir="l" state="m"/>
    <connection from=":D14_4" to="D14E14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D14_2" to="D14D13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D14_3" to="D14E14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D15_0" to="D15C15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D15_1" to="D15D14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D15_2" to="D15C15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D15_3" to="D15D14" fromLane="0" toLane="0" via=":D15_4_0" dir="l" state="m"/>
    <connection from=":D15_4" to="D15D14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D16_0" to="D16D15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D16_1" to="D16E16" fromLane="0" toLane="0" via=":D16_4_0" dir="l" state="m"/>
    <connection from=":D16_4" to="D16E16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D16_2" to="D16D15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D16_3" to="D16E16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D17_0" to="D17C17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D17_1" to="D17D16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D17_2" to="D17C17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D17_3" to="D17D16" fromLane="0" toLane="0" via=":D17_4_0" dir="l" state="m"/>
    <connection from=":D17_4" to="D17D16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D18_0" to="D18D17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D18_1" to="D18E18" fromLane="0" toLane="0" via=":D18_4_0" dir="l" state="m"/>
    <connection from=":D18_4" to="D18E18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D18_2" to="D18D17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D18_3" to="D18E18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D19_0" to="D19C19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D19_1" to="D19D18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D19_2" to="D19C19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D19_3" to="D19D18" fromLane="0" toLane="0" via=":D19_4_0" dir="l" state="m"/>
    <connection from=":D19_4" to="D19D18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2E2" fromLane="0" toLane="0" via=":D2_4_0" dir="l" state="m"/>
    <connection from=":D2_4" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D20_0" to="D20C20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D20_1" to="D20D19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D20_2" to="D20E20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D20_3" to="D20C20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D20_4" to="D20D19" fromLane="0" toLane="0" via=":D20_7_0" dir="l" state="m"/>
    <connection from=":D20_7" to="D20D19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D20_5" to="D20D19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D20_6" to="D20E20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D21_0" to="D21C21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D21_1" to="D21D20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D21_2" to="D21C21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D21_3" to="D21D20" fromLane="0" toLane="0" via=":D21_4_0" dir="l" state="m"/>
    <connection from=":D21_4" to="D21D20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D22_0" to="D22D21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D22_1" to="D22E22" fromLane="0" toLane="0" via=":D22_4_0" dir="l" state="m"/>
    <connection from=":D22_4" to="D22E22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D22_2" to="D22D21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D22_3" to="D22E22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D23_0" to="D23C23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D23_1" to="D23D22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D23_2" to="D23C23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D23_3" to="D23D22" fromLane="0" toLane="0" via=":D23_4_0" dir="l" state="m"/>
    <connection from=":D23_4" to="D23D22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D24_0" to="D24D23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D24_1" to="D24E24" fromLane="0" toLane="0" via=":D24_4_0" dir="l" state="m"/>
    <connection from=":D24_4" to="D24E24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D24_2" to="D24D23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D24_3" to="D24E24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D25_0" to="D25C25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D25_1" to="D25D24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D25_2" to="D25C25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D25_3" to="D25D24" fromLane="0" toLane="0" via=":D25_4_0" dir="l" state="m"/>
    <connection from=":D25_4" to="D25D24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D26_0" to="D26D25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D26_1" to="D26E26" fromLane="0" toLane="0" via=":D26_4_0" dir="l" state="m"/>
    <connection from=":D26_4" to="D26E26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D26_2" to="D26D25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D26_3" to="D26E26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D27_0" to="D27C27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D27_1" to="D27D26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D27_2" to="D27C27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D27_3" to="D27D26" fromLane="0" toLane="0" via=":D27_4_0" dir="l" state="m"/>
    <connection from=":D27_4" to="D27D26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D28_0" to="D28D27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D28_1" to="D28E28" fromLane="0" toLane="0" via=":D28_4_0" dir="l" state="m"/>
    <connection from=":D28_4" to="D28E28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D28_2" to="D28D27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D28_3" to="D28E28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D29_0" to="D29C29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D29_1" to="D29D28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D29_2" to="D29C29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D29_3" to="D29D28" fromLane="0" toLane="0" via=":D29_4_0" dir="l" state="m"/>
    <connection from=":D29_4" to="D29D28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" via=":D3_4_0" dir="l" state="m"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D30_0" to="D30C30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D30_1" to="D30D29" fromLane="0" toLane="0" via=":D30_4_0" dir="l" state="m"/>
    <connection from=":D30_4" to="D30D29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D30_2" to="D30D29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D30_3" to="D30E30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_0" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4E4" fromLane="0" toLane="0" via=":D4_4_0" dir="l" state="m"/>
    <connection from=":D4_4" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_2" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D4" fromLane="0" toLane="0" via=":D5_4_0" dir="l" state="m"/>
    <connection from=":D5_4" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_0" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6E6" fromLane="0" toLane="0" via=":D6_4_0" dir="l" state="m"/>
    <connection from=":D6_4" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_2" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_1" to="D7D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_2" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_3" to="D7D6" fromLane="0" toLane="0" via=":D7_4_0" dir="l" state="m"/>
    <connection from=":D7_4" to="D7D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_0" to="D8D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_1" to="D8E8" fromLane="0" toLane="0" via=":D8_4_0" dir="l" state="m"/>
    <connection from=":D8_4" to="D8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_2" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_3" to="D8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_0" to="D9C9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D9_1" to="D9D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_2" to="D9C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_3" to="D9D8" fromLane="0" toLane="0" via=":D9_4_0" dir="l" state="m"/>
    <connection from=":D9_4" to="D9D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_0" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_2" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_3" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" dir="l" state="m"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="0" via=":E1_4_0" dir="l" state="m"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E10_0" to="E10E11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E10_1" to="E10D10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E10_2" to="E10F10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E10_3" to="E10E11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E10_4" to="E10D10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E10_5" to="E10F10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E10_6" to="E10E11" fromLane="0" toLane="0" via=":E10_7_0" dir="l" state="m"/>
    <connection from=":E10_7" to="E10E11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E11_0" to="E11E12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E11_1" to="E11D11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E11_2" to="E11E12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E11_3" to="E11D11" fromLane="0" toLane="0" via=":E11_4_0" dir="l" state="m"/>
    <connection from=":E11_4" to="E11D11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E12_0" to="E12F12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E12_1" to="E12E13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E12_2" to="E12F12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E12_3" to="E12E13" fromLane="0" toLane="0" via=":E12_4_0" dir="l" state="m"/>
    <connection from=":E12_4" to="E12E13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E13_0" to="E13E14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E13_1" to="E13D13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E13_2" to="E13E14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E13_3" to="E13D13" fromLane="0" toLane="0" via=":E13_4_0" dir="l" state="m"/>
    <connection from=":E13_4" to="E13D13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E14_0" to="E14F14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E14_1" to="E14E15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E14_2" to="E14F14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E14_3" to="E14E15" fromLane="0" toLane="0" via=":E14_4_0" dir="l" state="m"/>
    <connection from=":E14_4" to="E14E15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E15_0" to="E15E16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E15_1" to="E15D15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E15_2" to="E15E16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E15_3" to="E15D15" fromLane="0" toLane="0" via=":E15_4_0" dir="l" state="m"/>
    <connection from=":E15_4" to="E15D15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E16_0" to="E16F16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E16_1" to="E16E17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E16_2" to="E16F16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E16_3" to="E16E17" fromLane="0" toLane="0" via=":E16_4_0" dir="l" state="m"/>
    <connection from=":E16_4" to="E16E17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E17_0" to="E17E18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E17_1" to="E17D17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E17_2" to="E17E18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E17_3" to="E17D17" fromLane="0" toLane="0" via=":E17_4_0" dir="l" state="m"/>
    <connection from=":E17_4" to="E17D17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E18_0" to="E18F18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E18_1" to="E18E19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E18_2" to="E18F18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E18_3" to="E18E19" fromLane="0" toLane="0" via=":E18_4_0" dir="l" state="m"/>
    <connection from=":E18_4" to="E18E19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E19_0" to="E19E20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E19_1" to="E19D19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E19_2" to="E19E20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E19_3" to="E19D19" fromLane="0" toLane="0" via=":E19_4_0" dir="l" state="m"/>
    <connection from=":E19_4" to="E19D19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" dir="l" state="m"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E20_0" to="E20E21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E20_1" to="E20D20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E20_2" to="E20F20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E20_3" to="E20E21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E20_4" to="E20D20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E20_5" to="E20F20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E20_6" to="E20E21" fromLane="0" toLane="0" via=":E20_7_0" dir="l" state="m"/>
    <connection from=":E20_7" to="E20E21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E21_0" to="E21E22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E21_1" to="E21D21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E21_2" to="E21E22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E21_3" to="E21D21" fromLane="0" toLane="0" via=":E21_4_0" dir="l" state="m"/>
    <connection from=":E21_4" to="E21D21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E22_0" to="E22F22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E22_1" to="E22E23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E22_2" to="E22F22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E22_3" to="E22E23" fromLane="0" toLane="0" via=":E22_4_0" dir="l" state="m"/>
    <connection from=":E22_4" to="E22E23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E23_0" to="E23E24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E23_1" to="E23D23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E23_2" to="E23E24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E23_3" to="E23D23" fromLane="0" toLane="0" via=":E23_4_0" dir="l" state="m"/>
    <connection from=":E23_4" to="E23D23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E24_0" to="E24F24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E24_1" to="E24E25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E24_2" to="E24F24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E24_3" to="E24E25" fromLane="0" toLane="0" via=":E24_4_0" dir="l" state="m"/>
    <connection from=":E24_4" to="E24E25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E25_0" to="E25E26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E25_1" to="E25D25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E25_2" to="E25E26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E25_3" to="E25D25" fromLane="0" toLane="0" via=":E25_4_0" dir="l" state="m"/>
    <connection from=":E25_4" to="E25D25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E26_0" to="E26F26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E26_1" to="E26E27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E26_2" to="E26F26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E26_3" to="E26E27" fromLane="0" toLane="0" via=":E26_4_0" dir="l" state="m"/>
    <connection from=":E26_4" to="E26E27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E27_0" to="E27E28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E27_1" to="E27D27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E27_2" to="E27E28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E27_3" to="E27D27" fromLane="0" toLane="0" via=":E27_4_0" dir="l" state="m"/>
    <connection from=":E27_4" to="E27D27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E28_0" to="E28F28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E28_1" to="E28E29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E28_2" to="E28F28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E28_3" to="E28E29" fromLane="0" toLane="0" via=":E28_4_0" dir="l" state="m"/>
    <connection from=":E28_4" to="E28E29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E29_0" to="E29E30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E29_1" to="E29D29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E29_2" to="E29E30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E29_3" to="E29D29" fromLane="0" toLane="0" via=":E29_4_0" dir="l" state="m"/>
    <connection from=":E29_4" to="E29D29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_3" to="E3D3" fromLane="0" toLane="0" via=":E3_4_0" dir="l" state="m"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E30_0" to="E30D30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E30_1" to="E30F30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E30_2" to="E30D30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E30_3" to="E30F30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_0" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_3" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" dir="l" state="m"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_0" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_2" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_3" to="E5D5" fromLane="0" toLane="0" via=":E5_4_0" dir="l" state="m"/>
    <connection from=":E5_4" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_0" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_3" to="E6E7" fromLane="0" toLane="0" via=":E6_4_0" dir="l" state="m"/>
    <connection from=":E6_4" to="E6E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_1" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_2" to="E7E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_3" to="E7D7" fromLane="0" toLane="0" via=":E7_4_0" dir="l" state="m"/>
    <connection from=":E7_4" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_0" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_1" to="E8E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_2" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_3" to="E8E9" fromLane="0" toLane="0" via=":E8_4_0" dir="l" state="m"/>
    <connection from=":E8_4" to="E8E9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E9_0" to="E9E10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E9_1" to="E9D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E9_2" to="E9E10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E9_3" to="E9D9" fromLane="0" toLane="0" via=":E9_4_0" dir="l" state="m"/>
    <connection from=":E9_4" to="E9D9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_1" to="F0G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_2" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_3" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_2" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_3" to="F1F0" fromLane="0" toLane="0" via=":F1_4_0" dir="l" state="m"/>
    <connection from=":F1_4" to="F1F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F10_0" to="F10E10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F10_1" to="F10F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F10_2" to="F10G10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F10_3" to="F10E10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F10_4" to="F10F9" fromLane="0" toLane="0" via=":F10_7_0" dir="l" state="m"/>
    <connection from=":F10_7" to="F10F9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F10_5" to="F10F9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F10_6" to="F10G10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F11_0" to="F11E11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F11_1" to="F11F10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F11_2" to="F11E11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F11_3" to="F11F10" fromLane="0" toLane="0" via=":F11_4_0" dir="l" state="m"/>
    <connection from=":F11_4" to="F11F10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F12_0" to="F12F11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F12_1" to="F12G12" fromLane="0" toLane="0" via=":F12_4_0" dir="l" state="m"/>
    <connection from=":F12_4" to="F12G12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F12_2" to="F12F11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F12_3" to="F12G12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F13_0" to="F13E13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F13_1" to="F13F12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F13_2" to="F13E13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F13_3" to="F13F12" fromLane="0" toLane="0" via=":F13_4_0" dir="l" state="m"/>
    <connection from=":F13_4" to="F13F12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F14_0" to="F14F13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F14_1" to="F14G14" fromLane="0" toLane="0" via=":F14_4_0" dir="l" state="m"/>
    <connection from=":F14_4" to="F14G14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F14_2" to="F14F13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F14_3" to="F14G14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F15_0" to="F15E15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F15_1" to="F15F14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F15_2" to="F15E15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F15_3" to="F15F14" fromLane="0" toLane="0" via=":F15_4_0" dir="l" state="m"/>
    <connection from=":F15_4" to="F15F14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F16_0" to="F16F15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F16_1" to="F16G16" fromLane="0" toLane="0" via=":F16_4_0" dir="l" state="m"/>
    <connection from=":F16_4" to="F16G16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F16_2" to="F16F15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F16_3" to="F16G16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F17_0" to="F17E17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F17_1" to="F17F16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F17_2" to="F17E17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F17_3" to="F17F16" fromLane="0" toLane="0" via=":F17_4_0" dir="l" state="m"/>
    <connection from=":F17_4" to="F17F16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F18_0" to="F18F17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F18_1" to="F18G18" fromLane="0" toLane="0" via=":F18_4_0" dir="l" state="m"/>
    <connection from=":F18_4" to="F18G18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F18_2" to="F18F17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F18_3" to="F18G18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F19_0" to="F19E19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F19_1" to="F19F18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F19_2" to="F19E19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F19_3" to="F19F18" fromLane="0" toLane="0" via=":F19_4_0" dir="l" state="m"/>
    <connection from=":F19_4" to="F19F18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_0" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_1" to="F2G2" fromLane="0" toLane="0" via=":F2_4_0" dir="l" state="m"/>
    <connection from=":F2_4" to="F2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_2" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_3" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F20_0" to="F20E20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F20_1" to="F20F19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F20_2" to="F20G20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F20_3" to="F20E20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F20_4" to="F20F19" fromLane="0" toLane="0" via=":F20_7_0" dir="l" state="m"/>
    <connection from=":F20_7" to="F20F19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F20_5" to="F20F19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F20_6" to="F20G20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F21_0" to="F21E21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F21_1" to="F21F20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F21_2" to="F21E21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F21_3" to="F21F20" fromLane="0" toLane="0" via=":F21_4_0" dir="l" state="m"/>
    <connection from=":F21_4" to="F21F20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F22_0" to="F22F21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F22_1" to="F22G22" fromLane="0" toLane="0" via=":F22_4_0" dir="l" state="m"/>
    <connection from=":F22_4" to="F22G22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F22_2" to="F22F21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F22_3" to="F22G22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F23_0" to="F23E23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F23_1" to="F23F22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F23_2" to="F23E23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F23_3" to="F23F22" fromLane="0" toLane="0" via=":F23_4_0" dir="l" state="m"/>
    <connection from=":F23_4" to="F23F22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F24_0" to="F24F23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F24_1" to="F24G24" fromLane="0" toLane="0" via=":F24_4_0" dir="l" state="m"/>
    <connection from=":F24_4" to="F24G24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F24_2" to="F24F23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F24_3" to="F24G24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F25_0" to="F25E25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F25_1" to="F25F24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F25_2" to="F25E25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F25_3" to="F25F24" fromLane="0" toLane="0" via=":F25_4_0" dir="l" state="m"/>
    <connection from=":F25_4" to="F25F24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F26_0" to="F26F25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F26_1" to="F26G26" fromLane="0" toLane="0" via=":F26_4_0" dir="l" state="m"/>
    <connection from=":F26_4" to="F26G26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F26_2" to="F26F25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F26_3" to="F26G26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F27_0" to="F27E27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F27_1" to="F27F26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F27_2" to="F27E27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F27_3" to="F27F26" fromLane="0" toLane="0" via=":F27_4_0" dir="l" state="m"/>
    <connection from=":F27_4" to="F27F26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F28_0" to="F28F27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F28_1" to="F28G28" fromLane="0" toLane="0" via=":F28_4_0" dir="l" state="m"/>
    <connection from=":F28_4" to="F28G28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F28_2" to="F28F27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F28_3" to="F28G28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F29_0" to="F29E29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F29_1" to="F29F28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F29_2" to="F29E29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F29_3" to="F29F28" fromLane="0" toLane="0" via=":F29_4_0" dir="l" state="m"/>
    <connection from=":F29_4" to="F29F28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_2" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F2" fromLane="0" toLane="0" via=":F3_4_0" dir="l" state="m"/>
    <connection from=":F3_4" to="F3F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F30_0" to="F30E30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F30_1" to="F30F29" fromLane="0" toLane="0" via=":F30_4_0" dir="l" state="m"/>
    <connection from=":F30_4" to="F30F29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F30_2" to="F30F29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F30_3" to="F30G30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_0" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_1" to="F4G4" fromLane="0" toLane="0" via=":F4_4_0" dir="l" state="m"/>
    <connection from=":F4_4" to="F4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_2" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_3" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_2" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_3" to="F5F4" fromLane="0" toLane="0" via=":F5_4_0" dir="l" state="m"/>
    <connection from=":F5_4" to="F5F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_0" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_1" to="F6G6" fromLane="0" toLane="0" via=":F6_4_0" dir="l" state="m"/>
    <connection from=":F6_4" to="F6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_2" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_3" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_1" to="F7F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_2" to="F7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_3" to="F7F6" fromLane="0" toLane="0" via=":F7_4_0" dir="l" state="m"/>
    <connection from=":F7_4" to="F7F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_0" to="F8F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_1" to="F8G8" fromLane="0" toLane="0" via=":F8_4_0" dir="l" state="m"/>
    <connection from=":F8_4" to="F8G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_2" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_3" to="F8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_0" to="F9E9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F9_1" to="F9F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_2" to="F9E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_3" to="F9F8" fromLane="0" toLane="0" via=":F9_4_0" dir="l" state="m"/>
    <connection from=":F9_4" to="F9F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G0_0" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_1" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_2" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_3" to="G0G1" fromLane="0" toLane="0" via=":G0_4_0" dir="l" state="m"/>
    <connection from=":G0_4" to="G0G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_0" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_1" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_2" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_3" to="G1F1" fromLane="0" toLane="0" via=":G1_4_0" dir="l" state="m"/>
    <connection from=":G1_4" to="G1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G10_0" to="G10G11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G10_1" to="G10F10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G10_2" to="G10H10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G10_3" to="G10G11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G10_4" to="G10F10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G10_5" to="G10H10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G10_6" to="G10G11" fromLane="0" toLane="0" via=":G10_7_0" dir="l" state="m"/>
    <connection from=":G10_7" to="G10G11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G11_0" to="G11G12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G11_1" to="G11F11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_2" to="G11G12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_3" to="G11F11" fromLane="0" toLane="0" via=":G11_4_0" dir="l" state="m"/>
    <connection from=":G11_4" to="G11F11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G12_0" to="G12H12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G12_1" to="G12G13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_2" to="G12H12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_3" to="G12G13" fromLane="0" toLane="0" via=":G12_4_0" dir="l" state="m"/>
    <connection from=":G12_4" to="G12G13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G13_0" to="G13G14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G13_1" to="G13F13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G13_2" to="G13G14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G13_3" to="G13F13" fromLane="0" toLane="0" via=":G13_4_0" dir="l" state="m"/>
    <connection from=":G13_4" to="G13F13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G14_0" to="G14H14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G14_1" to="G14G15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G14_2" to="G14H14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G14_3" to="G14G15" fromLane="0" toLane="0" via=":G14_4_0" dir="l" state="m"/>
    <connection from=":G14_4" to="G14G15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G15_0" to="G15G16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G15_1" to="G15F15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G15_2" to="G15G16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G15_3" to="G15F15" fromLane="0" toLane="0" via=":G15_4_0" dir="l" state="m"/>
    <connection from=":G15_4" to="G15F15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G16_0" to="G16H16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G16_1" to="G16G17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G16_2" to="G16H16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G16_3" to="G16G17" fromLane="0" toLane="0" via=":G16_4_0" dir="l" state="m"/>
    <connection from=":G16_4" to="G16G17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G17_0" to="G17G18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G17_1" to="G17F17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G17_2" to="G17G18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G17_3" to="G17F17" fromLane="0" toLane="0" via=":G17_4_0" dir="l" state="m"/>
    <connection from=":G17_4" to="G17F17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G18_0" to="G18H18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G18_1" to="G18G19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G18_2" to="G18H18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G18_3" to="G18G19" fromLane="0" toLane="0" via=":G18_4_0" dir="l" state="m"/>
    <connection from=":G18_4" to="G18G19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G19_0" to="G19G20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G19_1" to="G19F19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G19_2" to="G19G20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G19_3" to="G19F19" fromLane="0" toLane="0" via=":G19_4_0" dir="l" state="m"/>
    <connection from=":G19_4" to="G19F19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_0" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_1" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_2" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_3" to="G2G3" fromLane="0" toLane="0" via=":G2_4_0" dir="l" state="m"/>
    <connection from=":G2_4" to="G2G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G20_0" to="G20G21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G20_1" to="G20F20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G20_2" to="G20H20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G20_3" to="G20G21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G20_4" to="G20F20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G20_5" to="G20H20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G20_6" to="G20G21" fromLane="0" toLane="0" via=":G20_7_0" dir="l" state="m"/>
    <connection from=":G20_7" to="G20G21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G21_0" to="G21G22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G21_1" to="G21F21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_2" to="G21G22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_3" to="G21F21" fromLane="0" toLane="0" via=":G21_4_0" dir="l" state="m"/>
    <connection from=":G21_4" to="G21F21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G22_0" to="G22H22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G22_1" to="G22G23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_2" to="G22H22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_3" to="G22G23" fromLane="0" toLane="0" via=":G22_4_0" dir="l" state="m"/>
    <connection from=":G22_4" to="G22G23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G23_0" to="G23G24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G23_1" to="G23F23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G23_2" to="G23G24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G23_3" to="G23F23" fromLane="0" toLane="0" via=":G23_4_0" dir="l" state="m"/>
    <connection from=":G23_4" to="G23F23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G24_0" to="G24H24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G24_1" to="G24G25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G24_2" to="G24H24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G24_3" to="G24G25" fromLane="0" toLane="0" via=":G24_4_0" dir="l" state="m"/>
    <connection from=":G24_4" to="G24G25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G25_0" to="G25G26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G25_1" to="G25F25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G25_2" to="G25G26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G25_3" to="G25F25" fromLane="0" toLane="0" via=":G25_4_0" dir="l" state="m"/>
    <connection from=":G25_4" to="G25F25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G26_0" to="G26H26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G26_1" to="G26G27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G26_2" to="G26H26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G26_3" to="G26G27" fromLane="0" toLane="0" via=":G26_4_0" dir="l" state="m"/>
    <connection from=":G26_4" to="G26G27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G27_0" to="G27G28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G27_1" to="G27F27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G27_2" to="G27G28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G27_3" to="G27F27" fromLane="0" toLane="0" via=":G27_4_0" dir="l" state="m"/>
    <connection from=":G27_4" to="G27F27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G28_0" to="G28H28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G28_1" to="G28G29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G28_2" to="G28H28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G28_3" to="G28G29" fromLane="0" toLane="0" via=":G28_4_0" dir="l" state="m"/>
    <connection from=":G28_4" to="G28G29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G29_0" to="G29G30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G29_1" to="G29F29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G29_2" to="G29G30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G29_3" to="G29F29" fromLane="0" toLane="0" via=":G29_4_0" dir="l" state="m"/>
    <connection from=":G29_4" to="G29F29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_0" to="G3G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_1" to="G3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_2" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_3" to="G3F3" fromLane="0" toLane="0" via=":G3_4_0" dir="l" state="m"/>
    <connection from=":G3_4" to="G3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G30_0" to="G30F30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G30_1" to="G30H30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G30_2" to="G30F30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G30_3" to="G30H30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_0" to="G4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_1" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_2" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_3" to="G4G5" fromLane="0" toLane="0" via=":G4_4_0" dir="l" state="m"/>
    <connection from=":G4_4" to="G4G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_0" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_1" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_2" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_3" to="G5F5" fromLane="0" toLane="0" via=":G5_4_0" dir="l" state="m"/>
    <connection from=":G5_4" to="G5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_0" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_1" to="G6G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_2" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_3" to="G6G7" fromLane="0" toLane="0" via=":G6_4_0" dir="l" state="m"/>
    <connection from=":G6_4" to="G6G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_0" to="G7G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_1" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_2" to="G7G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_3" to="G7F7" fromLane="0" toLane="0" via=":G7_4_0" dir="l" state="m"/>
    <connection from=":G7_4" to="G7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_0" to="G8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_1" to="G8G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_2" to="G8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_3" to="G8G9" fromLane="0" toLane="0" via=":G8_4_0" dir="l" state="m"/>
    <connection from=":G8_4" to="G8G9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G9_0" to="G9G10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G9_1" to="G9F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G9_2" to="G9G10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G9_3" to="G9F9" fromLane="0" toLane="0" via=":G9_4_0" dir="l" state="m"/>
    <connection from=":G9_4" to="G9F9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_1" to="H0I0" fromLane="0" toLane="0" via=":H0_3_0" dir="l" state="m"/>
    <connection from=":H0_3" to="H0I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_2" to="H0I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_2" to="H1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_3" to="H1H0" fromLane="0" toLane="0" via=":H1_4_0" dir="l" state="m"/>
    <connection from=":H1_4" to="H1H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H10_0" to="H10G10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H10_1" to="H10H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H10_2" to="H10I10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H10_3" to="H10G10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H10_4" to="H10H9" fromLane="0" toLane="0" via=":H10_7_0" dir="l" state="m"/>
    <connection from=":H10_7" to="H10H9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H10_5" to="H10H9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H10_6" to="H10I10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H11_0" to="H11G11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H11_1" to="H11H10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H11_2" to="H11G11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H11_3" to="H11H10" fromLane="0" toLane="0" via=":H11_4_0" dir="l" state="m"/>
    <connection from=":H11_4" to="H11H10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H12_0" to="H12H11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H12_1" to="H12I12" fromLane="0" toLane="0" via=":H12_4_0" dir="l" state="m"/>
    <connection from=":H12_4" to="H12I12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H12_2" to="H12H11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H12_3" to="H12I12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H13_0" to="H13G13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H13_1" to="H13H12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H13_2" to="H13G13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H13_3" to="H13H12" fromLane="0" toLane="0" via=":H13_4_0" dir="l" state="m"/>
    <connection from=":H13_4" to="H13H12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H14_0" to="H14H13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H14_1" to="H14I14" fromLane="0" toLane="0" via=":H14_4_0" dir="l" state="m"/>
    <connection from=":H14_4" to="H14I14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H14_2" to="H14H13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H14_3" to="H14I14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H15_0" to="H15G15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H15_1" to="H15H14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H15_2" to="H15G15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H15_3" to="H15H14" fromLane="0" toLane="0" via=":H15_4_0" dir="l" state="m"/>
    <connection from=":H15_4" to="H15H14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H16_0" to="H16H15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H16_1" to="H16I16" fromLane="0" toLane="0" via=":H16_4_0" dir="l" state="m"/>
    <connection from=":H16_4" to="H16I16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H16_2" to="H16H15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H16_3" to="H16I16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H17_0" to="H17G17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H17_1" to="H17H16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H17_2" to="H17G17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H17_3" to="H17H16" fromLane="0" toLane="0" via=":H17_4_0" dir="l" state="m"/>
    <connection from=":H17_4" to="H17H16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H18_0" to="H18H17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H18_1" to="H18I18" fromLane="0" toLane="0" via=":H18_4_0" dir="l" state="m"/>
    <connection from=":H18_4" to="H18I18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H18_2" to="H18H17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H18_3" to="H18I18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H19_0" to="H19G19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H19_1" to="H19H18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H19_2" to="H19G19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H19_3" to="H19H18" fromLane="0" toLane="0" via=":H19_4_0" dir="l" state="m"/>
    <connection from=":H19_4" to="H19H18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_0" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_1" to="H2I2" fromLane="0" toLane="0" via=":H2_4_0" dir="l" state="m"/>
    <connection from=":H2_4" to="H2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_2" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_3" to="H2I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H20_0" to="H20G20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H20_1" to="H20H19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H20_2" to="H20I20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H20_3" to="H20G20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H20_4" to="H20H19" fromLane="0" toLane="0" via=":H20_7_0" dir="l" state="m"/>
    <connection from=":H20_7" to="H20H19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H20_5" to="H20H19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H20_6" to="H20I20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H21_0" to="H21G21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H21_1" to="H21H20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H21_2" to="H21G21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H21_3" to="H21H20" fromLane="0" toLane="0" via=":H21_4_0" dir="l" state="m"/>
    <connection from=":H21_4" to="H21H20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H22_0" to="H22H21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H22_1" to="H22I22" fromLane="0" toLane="0" via=":H22_4_0" dir="l" state="m"/>
    <connection from=":H22_4" to="H22I22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H22_2" to="H22H21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H22_3" to="H22I22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H23_0" to="H23G23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H23_1" to="H23H22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H23_2" to="H23G23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H23_3" to="H23H22" fromLane="0" toLane="0" via=":H23_4_0" dir="l" state="m"/>
    <connection from=":H23_4" to="H23H22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H24_0" to="H24H23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H24_1" to="H24I24" fromLane="0" toLane="0" via=":H24_4_0" dir="l" state="m"/>
    <connection from=":H24_4" to="H24I24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H24_2" to="H24H23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H24_3" to="H24I24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H25_0" to="H25G25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H25_1" to="H25H24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H25_2" to="H25G25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H25_3" to="H25H24" fromLane="0" toLane="0" via=":H25_4_0" dir="l" state="m"/>
    <connection from=":H25_4" to="H25H24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H26_0" to="H26H25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H26_1" to="H26I26" fromLane="0" toLane="0" via=":H26_4_0" dir="l" state="m"/>
    <connection from=":H26_4" to="H26I26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H26_2" to="H26H25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H26_3" to="H26I26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H27_0" to="H27G27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H27_1" to="H27H26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H27_2" to="H27G27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H27_3" to="H27H26" fromLane="0" toLane="0" via=":H27_4_0" dir="l" state="m"/>
    <connection from=":H27_4" to="H27H26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H28_0" to="H28H27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H28_1" to="H28I28" fromLane="0" toLane="0" via=":H28_4_0" dir="l" state="m"/>
    <connection from=":H28_4" to="H28I28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H28_2" to="H28H27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H28_3" to="H28I28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H29_0" to="H29G29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H29_1" to="H29H28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H29_2" to="H29G29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H29_3" to="H29H28" fromLane="0" toLane="0" via=":H29_4_0" dir="l" state="m"/>
    <connection from=":H29_4" to="H29H28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_2" to="H3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_3" to="H3H2" fromLane="0" toLane="0" via=":H3_4_0" dir="l" state="m"/>
    <connection from=":H3_4" to="H3H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H30_0" to="H30G30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H30_1" to="H30H29" fromLane="0" toLane="0" via=":H30_3_0" dir="l" state="m"/>
    <connection from=":H30_3" to="H30H29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H30_2" to="H30H29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_0" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_1" to="H4I4" fromLane="0" toLane="0" via=":H4_4_0" dir="l" state="m"/>
    <connection from=":H4_4" to="H4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_2" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_3" to="H4I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_2" to="H5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_3" to="H5H4" fromLane="0" toLane="0" via=":H5_4_0" dir="l" state="m"/>
    <connection from=":H5_4" to="H5H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_0" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_1" to="H6I6" fromLane="0" toLane="0" via=":H6_4_0" dir="l" state="m"/>
    <connection from=":H6_4" to="H6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_2" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_3" to="H6I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_1" to="H7H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_2" to="H7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_3" to="H7H6" fromLane="0" toLane="0" via=":H7_4_0" dir="l" state="m"/>
    <connection from=":H7_4" to="H7H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_0" to="H8H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_1" to="H8I8" fromLane="0" toLane="0" via=":H8_4_0" dir="l" state="m"/>
    <connection from=":H8_4" to="H8I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_2" to="H8H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_3" to="H8I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_0" to="H9G9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H9_1" to="H9H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_2" to="H9G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_3" to="H9H8" fromLane="0" toLane="0" via=":H9_4_0" dir="l" state="m"/>
    <connection from=":H9_4" to="H9H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I0_0" to="I0I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_0" to="I1I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_1" to="I1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I10_0" to="I10I11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I10_1" to="I10H10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I10_2" to="I10I11" fromLane="0" toLane="0" via=":I10_3_0" dir="l" state="m"/>
    <connection from=":I10_3" to="I10I11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I11_0" to="I11I12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I11_1" to="I11H11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I12_0" to="I12I13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I12_1" to="I12I13" fromLane="0" toLane="0" via=":I12_2_0" dir="l" state="m"/>
    <connection from=":I12_2" to="I12I13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I13_0" to="I13I14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I13_1" to="I13H13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I14_0" to="I14I15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I14_1" to="I14I15" fromLane="0" toLane="0" via=":I14_2_0" dir="l" state="m"/>
    <connection from=":I14_2" to="I14I15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I15_0" to="I15I16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I15_1" to="I15H15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I16_0" to="I16I17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I16_1" to="I16I17" fromLane="0" toLane="0" via=":I16_2_0" dir="l" state="m"/>
    <connection from=":I16_2" to="I16I17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I17_0" to="I17I18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I17_1" to="I17H17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I18_0" to="I18I19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I18_1" to="I18I19" fromLane="0" toLane="0" via=":I18_2_0" dir="l" state="m"/>
    <connection from=":I18_2" to="I18I19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I19_0" to="I19I20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I19_1" to="I19H19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_0" to="I2I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_1" to="I2I3" fromLane="0" toLane="0" via=":I2_2_0" dir="l" state="m"/>
    <connection from=":I2_2" to="I2I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I20_0" to="I20I21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I20_1" to="I20H20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I20_2" to="I20I21" fromLane="0" toLane="0" via=":I20_3_0" dir="l" state="m"/>
    <connection from=":I20_3" to="I20I21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I21_0" to="I21I22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I21_1" to="I21H21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I22_0" to="I22I23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I22_1" to="I22I23" fromLane="0" toLane="0" via=":I22_2_0" dir="l" state="m"/>
    <connection from=":I22_2" to="I22I23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I23_0" to="I23I24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I23_1" to="I23H23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I24_0" to="I24I25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I24_1" to="I24I25" fromLane="0" toLane="0" via=":I24_2_0" dir="l" state="m"/>
    <connection from=":I24_2" to="I24I25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I25_0" to="I25I26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I25_1" to="I25H25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I26_0" to="I26I27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I26_1" to="I26I27" fromLane="0" toLane="0" via=":I26_2_0" dir="l" state="m"/>
    <connection from=":I26_2" to="I26I27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I27_0" to="I27I28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I27_1" to="I27H27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I28_0" to="I28I29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I28_1" to="I28I29" fromLane="0" toLane="0" via=":I28_2_0" dir="l" state="m"/>
    <connection from=":I28_2" to="I28I29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I29_0" to="I29I30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I29_1" to="I29H29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_0" to="I3I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_1" to="I3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I30_0" to="I30H30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_0" to="I4I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_1" to="I4I5" fromLane="0" toLane="0" via=":I4_2_0" dir="l" state="m"/>
    <connection from=":I4_2" to="I4I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_0" to="I5I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_1" to="I5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_0" to="I6I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_1" to="I6I7" fromLane="0" toLane="0" via=":I6_2_0" dir="l" state="m"/>
    <connection from=":I6_2" to="I6I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_0" to="I7I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_1" to="I7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_0" to="I8I9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_1" to="I8I9" fromLane="0" toLane="0" via=":I8_2_0" dir="l" state="m"/>
    <connection from=":I8_2" to="I8I9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I9_0" to="I9I10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I9_1" to="I9H9" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
