<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9958395981042191</minHitRate>
    <maxFalseAlarm>0.6838305520458344</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>34</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode>
  </featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.0810072422027588</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 81 -0.0583980530500412</internalNodes>
          <leafValues>0.37513279914855957 -0.70904940366745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.0032082656398415565</internalNodes>
          <leafValues>-0.3522571623325348 0.48107579350471497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.007600882556289434</internalNodes>
          <leafValues>0.5699374675750732 -0.24460050463676453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.018760651350021362</internalNodes>
          <leafValues>-0.16732491552829742 0.6428770422935486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.01611684449017048</internalNodes>
          <leafValues>0.6172026991844177 -0.16210995614528656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.0014829185092821717</internalNodes>
          <leafValues>0.13028299808502197 -0.831352174282074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.003282301826402545</internalNodes>
          <leafValues>0.42405176162719727 -0.21903511881828308</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.013368844985962</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 54 -0.0071047344245016575</internalNodes>
          <leafValues>0.27360260486602783 -0.6253955364227295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.01469818688929081</internalNodes>
          <leafValues>0.5749076008796692 -0.2285429835319519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.022804686799645424</internalNodes>
          <leafValues>0.3518112301826477 -0.3541454076766968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.01987035945057869</internalNodes>
          <leafValues>0.5600686073303223 -0.18719691038131714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.016957227140665054</internalNodes>
          <leafValues>0.6275217533111572 -0.14421463012695312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.016385801136493683</internalNodes>
          <leafValues>0.598538339138031 -0.1486090123653412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.010807485319674015</internalNodes>
          <leafValues>0.5926828980445862 -0.1555442065000534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.0109716160222888</internalNodes>
          <leafValues>-0.16988976299762726 0.6313078999519348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.0011318870820105076</internalNodes>
          <leafValues>-0.6246630549430847 0.16392236948013306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.0009168937685899436</internalNodes>
          <leafValues>0.13029058277606964 -0.7127692103385925</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.4509382247924805</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 65 0.004028224851936102</internalNodes>
          <leafValues>-0.25528836250305176 0.46653518080711365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.021002918481826782</internalNodes>
          <leafValues>0.23473593592643738 -0.49785369634628296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.01077920664101839</internalNodes>
          <leafValues>-0.23396669328212738 0.5110546350479126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.0021437429822981358</internalNodes>
          <leafValues>0.18247409164905548 -0.5375701189041138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.00999112706631422</internalNodes>
          <leafValues>0.4536772668361664 -0.21792976558208466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.003230291185900569</internalNodes>
          <leafValues>0.13121789693832397 -0.6804871559143066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.01112575177103281</internalNodes>
          <leafValues>-0.262565940618515 0.35907959938049316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.010879216715693474</internalNodes>
          <leafValues>0.20630179345607758 -0.3934013843536377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.007510022260248661</internalNodes>
          <leafValues>0.6134255528450012 -0.1523439586162567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.01563437469303608</internalNodes>
          <leafValues>0.6041601896286011 -0.16246700286865234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.013229211792349815</internalNodes>
          <leafValues>0.4486340582370758 -0.16002057492733002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.0031949293334037066</internalNodes>
          <leafValues>0.5032711029052734 -0.1506163626909256</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.532497525215149</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 59 -0.0070136007852852345</internalNodes>
          <leafValues>0.19545580446720123 -0.6268932819366455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.014111950993537903</internalNodes>
          <leafValues>0.5175913572311401 -0.2559422552585602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.010750647634267807</internalNodes>
          <leafValues>-0.14969953894615173 0.5376668572425842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.03406994044780731</internalNodes>
          <leafValues>0.16663463413715363 -0.5393429398536682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.016530998051166534</internalNodes>
          <leafValues>-0.1304064840078354 0.6393348574638367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.012669773772358894</internalNodes>
          <leafValues>0.39863601326942444 -0.17861968278884888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.012095529586076736</internalNodes>
          <leafValues>0.45949432253837585 -0.152216374874115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.00040504528442397714</internalNodes>
          <leafValues>-0.7463886141777039 0.10890750586986542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00028506742091849446</internalNodes>
          <leafValues>0.13438424468040466 -0.5790884494781494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.01046660915017128</internalNodes>
          <leafValues>-0.20187674462795258 0.41384458541870117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.009287143126130104</internalNodes>
          <leafValues>0.3973841667175293 -0.17746330797672272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.016040775924921036</internalNodes>
          <leafValues>0.5485815405845642 -0.13497404754161835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.00042629550443962216</internalNodes>
          <leafValues>-0.5675004124641418 0.1315673142671585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.0015672341687604785</internalNodes>
          <leafValues>0.36515966057777405 -0.1891808658838272</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.3338797092437744</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 115 -0.0074706776067614555</internalNodes>
          <leafValues>0.5066629648208618 -0.27282246947288513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.012172605842351913</internalNodes>
          <leafValues>0.4782649278640747 -0.22188344597816467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.0018005247693508863</internalNodes>
          <leafValues>-0.27982407808303833 0.3457002341747284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.00018062943127006292</internalNodes>
          <leafValues>-0.5287334322929382 0.15391908586025238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.11078472435474396</internalNodes>
          <leafValues>-0.834133505821228 0.09368281811475754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.031841691583395004</internalNodes>
          <leafValues>0.6173627972602844 -0.14113764464855194</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.000491882034111768</internalNodes>
          <leafValues>0.16283376514911652 -0.5287469625473022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.019970018416643143</internalNodes>
          <leafValues>0.5085411667823792 -0.18404945731163025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.00283605232834816</internalNodes>
          <leafValues>0.3652594983577728 -0.19534294307231903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.003067987272515893</internalNodes>
          <leafValues>0.3481124937534332 -0.20740477740764618</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.006605826318264008</internalNodes>
          <leafValues>0.45567449927330017 -0.1541895568370819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0004959653597325087</internalNodes>
          <leafValues>0.15313923358917236 -0.5219654440879822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.010211698710918427</internalNodes>
          <leafValues>0.39189058542251587 -0.17555966973304749</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.0670617818832397</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 116 -0.00971690472215414</internalNodes>
          <leafValues>0.4529709219932556 -0.24106357991695404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.02634677104651928</internalNodes>
          <leafValues>0.6593043804168701 -0.14019927382469177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.06874215602874756</internalNodes>
          <leafValues>0.43502312898635864 -0.18944133818149567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.03350397199392319</internalNodes>
          <leafValues>0.12679272890090942 -0.6730578541755676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.01717032492160797</internalNodes>
          <leafValues>0.4901394546031952 -0.17935842275619507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.01321324147284031</internalNodes>
          <leafValues>0.48754698038101196 -0.15436047315597534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.011682313866913319</internalNodes>
          <leafValues>0.4083198606967926 -0.18457475304603577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.009114215150475502</internalNodes>
          <leafValues>0.3960230052471161 -0.22814102470874786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.02024141326546669</internalNodes>
          <leafValues>0.2141048163175583 -0.41818997263908386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0001821526966523379</internalNodes>
          <leafValues>0.14460419118404388 -0.5128796696662903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.006276623345911503</internalNodes>
          <leafValues>0.47341981530189514 -0.17083542048931122</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.1486998796463013</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 103 -0.006315721198916435</internalNodes>
          <leafValues>0.5987311601638794 -0.16011786460876465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.017131173983216286</internalNodes>
          <leafValues>0.39576342701911926 -0.1953119933605194</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0006124206120148301</internalNodes>
          <leafValues>-0.5899081230163574 0.1429777294397354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.005036018788814545</internalNodes>
          <leafValues>0.45112836360931396 -0.16873699426651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.00044560153037309647</internalNodes>
          <leafValues>0.10680690407752991 -0.7112480998039246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.010091358795762062</internalNodes>
          <leafValues>0.1896396428346634 -0.3654433786869049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.009093456901609898</internalNodes>
          <leafValues>0.36171409487724304 -0.20747512578964233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.020521756261587143</internalNodes>
          <leafValues>-0.12090706080198288 0.6031417846679688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0006924493936821818</internalNodes>
          <leafValues>-0.7875351905822754 0.09884999692440033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.00433790497481823</internalNodes>
          <leafValues>-0.156301349401474 0.5577123165130615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0038755086716264486</internalNodes>
          <leafValues>-0.13018225133419037 0.4953954517841339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.003494427539408207</internalNodes>
          <leafValues>0.4883352220058441 -0.1329929679632187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.0015575748402625322</internalNodes>
          <leafValues>-0.763205349445343 0.09170045703649521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.01995128020644188</internalNodes>
          <leafValues>0.511402428150177 -0.13872122764587402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.005215172190219164</internalNodes>
          <leafValues>0.3416200280189514 -0.17067843675613403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.030295532196760178</internalNodes>
          <leafValues>0.16723215579986572 -0.387736976146698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.002634678967297077</internalNodes>
          <leafValues>0.33098334074020386 -0.18000034987926483</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.2100950479507446</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 18 -0.010387532413005829</internalNodes>
          <leafValues>0.5615061521530151 -0.21156547963619232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.002184842713177204</internalNodes>
          <leafValues>-0.2561724781990051 0.3322862982749939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.008091752417385578</internalNodes>
          <leafValues>-0.17477604746818542 0.39121121168136597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.016745835542678833</internalNodes>
          <leafValues>0.461914986371994 -0.1738603711128235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.002259330591186881</internalNodes>
          <leafValues>0.3828486204147339 -0.1478181779384613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.001022458542138338</internalNodes>
          <leafValues>0.112123042345047 -0.583223283290863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.006044572219252586</internalNodes>
          <leafValues>-0.1471572071313858 0.4527055323123932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.014535084366798401</internalNodes>
          <leafValues>0.4591157138347626 -0.12568800151348114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.02985971048474312</internalNodes>
          <leafValues>0.5882368683815002 -0.0913681760430336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.013607596978545189</internalNodes>
          <leafValues>0.1429615020751953 -0.4430093765258789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.01058338861912489</internalNodes>
          <leafValues>-0.14608082175254822 0.450926274061203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.019841957837343216</internalNodes>
          <leafValues>-0.10235618054866791 0.5733602046966553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.0737679973244667</internalNodes>
          <leafValues>-0.6987614631652832 0.09693517535924911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.0067338766530156136</internalNodes>
          <leafValues>0.36870118975639343 -0.15791970491409302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.032574526965618134</internalNodes>
          <leafValues>0.4810486435890198 -0.12062425166368484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.021845422685146332</internalNodes>
          <leafValues>0.45430928468704224 -0.10790110379457474</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.1937992572784424</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 0.03000352531671524</internalNodes>
          <leafValues>-0.14134226739406586 0.6267510056495667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0014868145808577538</internalNodes>
          <leafValues>0.1285533756017685 -0.6096841096878052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.012799701653420925</internalNodes>
          <leafValues>0.37714672088623047 -0.20589466392993927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.011719578877091408</internalNodes>
          <leafValues>0.3674609363079071 -0.1775672286748886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.013724974356591702</internalNodes>
          <leafValues>-0.13886599242687225 0.5390196442604065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.02904704585671425</internalNodes>
          <leafValues>0.629389226436615 -0.08543730527162552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.020366540178656578</internalNodes>
          <leafValues>0.4426013231277466 -0.13171207904815674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.0007770944503135979</internalNodes>
          <leafValues>-0.47064870595932007 0.13373567163944244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.00043636985355988145</internalNodes>
          <leafValues>0.11963847279548645 -0.4513324499130249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.014893755316734314</internalNodes>
          <leafValues>-0.11638013273477554 0.5368624925613403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.002308422001078725</internalNodes>
          <leafValues>-0.09922557324171066 0.5140100121498108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.013687828555703163</internalNodes>
          <leafValues>-0.1261061578989029 0.4125422537326813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.002953407121822238</internalNodes>
          <leafValues>0.33731862902641296 -0.16234518587589264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.0014193460810929537</internalNodes>
          <leafValues>0.367268443107605 -0.1470288783311844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.006229679100215435</internalNodes>
          <leafValues>0.10414508730173111 -0.5588840246200562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.0025315298698842525</internalNodes>
          <leafValues>0.41053032875061035 -0.15108399093151093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.0007646906306035817</internalNodes>
          <leafValues>-0.24104109406471252 0.26206284761428833</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.3903253078460693</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 170 0.022267403081059456</internalNodes>
          <leafValues>-0.11373693495988846 0.6295479536056519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.018576091155409813</internalNodes>
          <leafValues>0.5874183177947998 -0.13792921602725983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0021163104102015495</internalNodes>
          <leafValues>0.4034669101238251 -0.18078497052192688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.008064722642302513</internalNodes>
          <leafValues>-0.1953660249710083 0.311553955078125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.006548848003149033</internalNodes>
          <leafValues>0.276610791683197 -0.21504054963588715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.0024428842589259148</internalNodes>
          <leafValues>0.11337068676948547 -0.5875502228736877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.014419790357351303</internalNodes>
          <leafValues>0.42604419589042664 -0.15080846846103668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.007862929254770279</internalNodes>
          <leafValues>0.09174852073192596 -0.6624078750610352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.007126411888748407</internalNodes>
          <leafValues>-0.15863530337810516 0.4035293757915497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0002562132722232491</internalNodes>
          <leafValues>-0.5735774040222168 0.11231382936239243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.006534728221595287</internalNodes>
          <leafValues>0.41251546144485474 -0.13573980331420898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.034907594323158264</internalNodes>
          <leafValues>0.4182600975036621 -0.125005304813385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.03384162485599518</internalNodes>
          <leafValues>0.41513994336128235 -0.13522592186927795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0004920415813103318</internalNodes>
          <leafValues>0.0809328705072403 -0.6682482957839966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.021909015253186226</internalNodes>
          <leafValues>0.4269314706325531 -0.11967314034700394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.007037208881229162</internalNodes>
          <leafValues>0.3282344937324524 -0.16627605259418488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.010442184284329414</internalNodes>
          <leafValues>0.4120444357395172 -0.11318942159414291</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.010000191628932953</internalNodes>
          <leafValues>0.14102351665496826 -0.35124456882476807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.011264673434197903</internalNodes>
          <leafValues>0.3610973060131073 -0.13335523009300232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.006173521280288696</internalNodes>
          <leafValues>0.3217448592185974 -0.15057805180549622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.0015979992458596826</internalNodes>
          <leafValues>0.30921947956085205 -0.12766021490097046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.0004404238425195217</internalNodes>
          <leafValues>0.06414787471294403 -0.6761839389801025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.012520669028162956</internalNodes>
          <leafValues>-0.09538338333368301 0.49166062474250793</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.1683032512664795</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 196 -0.02836461365222931</internalNodes>
          <leafValues>0.5580599308013916 -0.1453777402639389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0014297047164291143</internalNodes>
          <leafValues>-0.2687367796897888 0.26575398445129395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.005843856371939182</internalNodes>
          <leafValues>0.34996315836906433 -0.17137359082698822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.0015857149846851826</internalNodes>
          <leafValues>0.08913706243038177 -0.5643101334571838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.010487452149391174</internalNodes>
          <leafValues>0.32490986585617065 -0.15902501344680786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.014973213896155357</internalNodes>
          <leafValues>-0.15707513689994812 0.46330443024635315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.010648232884705067</internalNodes>
          <leafValues>0.3679425120353699 -0.1335347443819046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.02037668228149414</internalNodes>
          <leafValues>0.41380763053894043 -0.11615101248025894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.03330919146537781</internalNodes>
          <leafValues>0.14420688152313232 -0.3986383378505707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.01929977536201477</internalNodes>
          <leafValues>0.4296129047870636 -0.1330329328775406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.001119090709835291</internalNodes>
          <leafValues>-0.7245440483093262 0.07273146510124207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.0016726719914004207</internalNodes>
          <leafValues>0.3901476263999939 -0.13332264125347137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.03701890632510185</internalNodes>
          <leafValues>0.4059203565120697 -0.12273231148719788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.0025544397067278624</internalNodes>
          <leafValues>-0.10030391812324524 0.49132421612739563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.0004273559898138046</internalNodes>
          <leafValues>-0.5446267127990723 0.09851154685020447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.0020539124961942434</internalNodes>
          <leafValues>-0.7493909597396851 0.0532347708940506</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.2150592803955078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 65 0.005514873191714287</internalNodes>
          <leafValues>-0.19201302528381348 0.35815951228141785</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.008838729932904243</internalNodes>
          <leafValues>-0.15351128578186035 0.3952624499797821</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.004870261996984482</internalNodes>
          <leafValues>-0.44310566782951355 0.13160434365272522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.1613461822271347</internalNodes>
          <leafValues>-0.13229598104953766 0.441657155752182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.001443762332201004</internalNodes>
          <leafValues>0.11519046872854233 -0.45442867279052734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.018405238166451454</internalNodes>
          <leafValues>0.06082732230424881 -0.734386682510376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.012089384719729424</internalNodes>
          <leafValues>0.36557647585868835 -0.13410684466362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.03705177456140518</internalNodes>
          <leafValues>-0.06821642071008682 0.5995516777038574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.09669690579175949</internalNodes>
          <leafValues>0.3449147343635559 -0.12253236770629883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.01729271560907364</internalNodes>
          <leafValues>-0.10414091497659683 0.438927561044693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.020316561684012413</internalNodes>
          <leafValues>0.0774524137377739 -0.5889694690704346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.007892449386417866</internalNodes>
          <leafValues>0.2886682152748108 -0.17290055751800537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.00840669497847557</internalNodes>
          <leafValues>0.28576239943504333 -0.16337543725967407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0002521061687730253</internalNodes>
          <leafValues>-0.5515224933624268 0.08978012949228287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.030454985797405243</internalNodes>
          <leafValues>0.48189112544059753 -0.1056213304400444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.009204274043440819</internalNodes>
          <leafValues>0.33857885003089905 -0.12824971973896027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.010977264493703842</internalNodes>
          <leafValues>0.35724812746047974 -0.1139000877737999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.003657588269561529</internalNodes>
          <leafValues>0.11790543794631958 -0.37273573875427246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.007462875451892614</internalNodes>
          <leafValues>-0.49641311168670654 0.08171898871660233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 0.08297079801559448</internalNodes>
          <leafValues>0.059535201638936996 -0.6228832006454468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.015914227813482285</internalNodes>
          <leafValues>0.35314688086509705 -0.1243671178817749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.010291636921465397</internalNodes>
          <leafValues>-0.1300055831670761 0.314582884311676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0010009118122979999</internalNodes>
          <leafValues>-0.40076935291290283 0.10297814011573792</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.1938539743423462</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 7 0.007462536916136742</internalNodes>
          <leafValues>-0.12285403162240982 0.42556679248809814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.0006325210561044514</internalNodes>
          <leafValues>0.0736936703324318 -0.6983348727226257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.013254532590508461</internalNodes>
          <leafValues>-0.1581888347864151 0.3085850775241852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.002630799077451229</internalNodes>
          <leafValues>0.2909109592437744 -0.17324557900428772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.04972321167588234</internalNodes>
          <leafValues>-0.05753961578011513 0.6855146884918213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.017915137112140656</internalNodes>
          <leafValues>0.3924524486064911 -0.10889610648155212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0014632092788815498</internalNodes>
          <leafValues>-0.23390325903892517 0.17857733368873596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.02935180813074112</internalNodes>
          <leafValues>-0.0856306180357933 0.44704142212867737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.00427200086414814</internalNodes>
          <leafValues>0.2899690568447113 -0.13960416615009308</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.0018648705445230007</internalNodes>
          <leafValues>-0.6577408909797668 0.062262240797281265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.014718819409608841</internalNodes>
          <leafValues>0.3027750253677368 -0.1446729302406311</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.0290200337767601</internalNodes>
          <leafValues>0.3191033601760864 -0.12510180473327637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.000683536403812468</internalNodes>
          <leafValues>0.08138208836317062 -0.5397971868515015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.010964307934045792</internalNodes>
          <leafValues>-0.12082785367965698 0.33411121368408203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0023686792701482773</internalNodes>
          <leafValues>-0.5671241879463196 0.06916091591119766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.015498427674174309</internalNodes>
          <leafValues>0.21948906779289246 -0.17509245872497559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.009800275787711143</internalNodes>
          <leafValues>0.09014536440372467 -0.4502052068710327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.005846420302987099</internalNodes>
          <leafValues>0.2985081374645233 -0.13313882052898407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.00619677547365427</internalNodes>
          <leafValues>0.2693832516670227 -0.1465195268392563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.04849393665790558</internalNodes>
          <leafValues>-0.5879600048065186 0.07429277896881104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0004632890922948718</internalNodes>
          <leafValues>0.07768353074789047 -0.47109895944595337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.012645261362195015</internalNodes>
          <leafValues>0.313496857881546 -0.12568159401416779</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.006669537164270878</internalNodes>
          <leafValues>-0.12034766376018524 0.3044587969779968</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.2869093418121338</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 118 -0.02073763497173786</internalNodes>
          <leafValues>0.3687739074230194 -0.15406419336795807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.007501691579818726</internalNodes>
          <leafValues>0.3126673102378845 -0.17830953001976013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.003259570337831974</internalNodes>
          <leafValues>-0.15459296107292175 0.3083120882511139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.025887636467814445</internalNodes>
          <leafValues>0.5549705028533936 -0.0715300589799881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.01843678206205368</internalNodes>
          <leafValues>-0.07963545620441437 0.5343736410140991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.0029626991599798203</internalNodes>
          <leafValues>0.09831412881612778 -0.48894524574279785</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.026737112551927567</internalNodes>
          <leafValues>0.2851833999156952 -0.15134906768798828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.021103914827108383</internalNodes>
          <leafValues>0.09853682667016983 -0.4551963806152344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.01689768210053444</internalNodes>
          <leafValues>0.2665381133556366 -0.17191500961780548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.011006679385900497</internalNodes>
          <leafValues>0.34071335196495056 -0.12681472301483154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.026101164519786835</internalNodes>
          <leafValues>-0.09810914099216461 0.492421418428421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.0031890259124338627</internalNodes>
          <leafValues>0.3305426239967346 -0.1158050149679184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.0032515311613678932</internalNodes>
          <leafValues>0.34185194969177246 -0.1342550367116928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.022141363471746445</internalNodes>
          <leafValues>-0.07996195554733276 0.5055403709411621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.004885072819888592</internalNodes>
          <leafValues>0.10450209677219391 -0.4056638777256012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.006028990261256695</internalNodes>
          <leafValues>0.2517523169517517 -0.16211943328380585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.006359230261296034</internalNodes>
          <leafValues>-0.4738125801086426 0.08027777075767517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.013830028474330902</internalNodes>
          <leafValues>0.27460137009620667 -0.13847821950912476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.011092888191342354</internalNodes>
          <leafValues>0.08109869807958603 -0.5530471205711365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.001120563130825758</internalNodes>
          <leafValues>0.08603955060243607 -0.3609978258609772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.00042509613558650017</internalNodes>
          <leafValues>-0.24753381311893463 0.15870408713817596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.011113353073596954</internalNodes>
          <leafValues>-0.10723832249641418 0.3441484868526459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.005498871207237244</internalNodes>
          <leafValues>0.2930857241153717 -0.11327541619539261</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.0073807258158922195</internalNodes>
          <leafValues>0.285500705242157 -0.11694590747356415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.01303984597325325</internalNodes>
          <leafValues>0.2853962779045105 -0.1154409795999527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.021098623052239418</internalNodes>
          <leafValues>-0.10572116822004318 0.34649336338043213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.0013692710781469941</internalNodes>
          <leafValues>0.05979154258966446 -0.6432490348815918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.0007738473359495401</internalNodes>
          <leafValues>0.322412371635437 -0.11706562340259552</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.1501935720443726</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 115 -0.007384621538221836</internalNodes>
          <leafValues>0.3066186010837555 -0.2110304981470108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.010104881599545479</internalNodes>
          <leafValues>0.304946631193161 -0.1432574838399887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0005556849064305425</internalNodes>
          <leafValues>-0.6790398955345154 0.06308528780937195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.00042565385228954256</internalNodes>
          <leafValues>-0.2722057104110718 0.1482439488172531</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.029209952801465988</internalNodes>
          <leafValues>-0.0951981246471405 0.4290652275085449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.0027722136583179235</internalNodes>
          <leafValues>0.2123255580663681 -0.2107214778661728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.03901955112814903</internalNodes>
          <leafValues>0.05682041123509407 -0.7565114498138428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.004340787883847952</internalNodes>
          <leafValues>0.0664268508553505 -0.5187869668006897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 0.008892678655683994</internalNodes>
          <leafValues>-0.11391954869031906 0.36967334151268005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.00089029356604442</internalNodes>
          <leafValues>-0.630901038646698 0.05583721399307251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.0740383192896843</internalNodes>
          <leafValues>-0.047073714435100555 0.783607006072998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.08785925805568695</internalNodes>
          <leafValues>-0.7030436396598816 0.052944619208574295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.034387074410915375</internalNodes>
          <leafValues>0.05002976953983307 -0.6011518836021423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.007985062897205353</internalNodes>
          <leafValues>0.24234351515769958 -0.13905130326747894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.0019299776758998632</internalNodes>
          <leafValues>0.057438869029283524 -0.5659390687942505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0013428208185359836</internalNodes>
          <leafValues>0.2698034644126892 -0.12907618284225464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.06874091923236847</internalNodes>
          <leafValues>-0.4791222810745239 0.06572584807872772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.0069077350199222565</internalNodes>
          <leafValues>-0.08030011504888535 0.4320893883705139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.013426808640360832</internalNodes>
          <leafValues>0.312201589345932 -0.09961865842342377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.0068491739220917225</internalNodes>
          <leafValues>0.2866164445877075 -0.15556325018405914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0008323857327923179</internalNodes>
          <leafValues>0.07381072640419006 -0.46935445070266724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.021415287628769875</internalNodes>
          <leafValues>-0.48666277527809143 0.06602966040372849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.0042492724023759365</internalNodes>
          <leafValues>-0.5396913290023804 0.055857472121715546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.015179320238530636</internalNodes>
          <leafValues>-0.08269854635000229 0.4121491014957428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.004695413168519735</internalNodes>
          <leafValues>0.21793107688426971 -0.14421331882476807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.0036803698167204857</internalNodes>
          <leafValues>0.09345592558383942 -0.3487716019153595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.0020302440971136093</internalNodes>
          <leafValues>0.2805998623371124 -0.12588618695735931</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0001452750584576279</internalNodes>
          <leafValues>-0.25393038988113403 0.12627221643924713</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.1614428758621216</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 144 -0.0040779029950499535</internalNodes>
          <leafValues>0.14754264056682587 -0.40296706557273865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.02880263514816761</internalNodes>
          <leafValues>0.47724276781082153 -0.1271747499704361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00044615427032113075</internalNodes>
          <leafValues>0.08002627640962601 -0.7164260745048523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.013630297034978867</internalNodes>
          <leafValues>0.30593207478523254 -0.18474270403385162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.007399038411676884</internalNodes>
          <leafValues>0.28376442193984985 -0.17596067488193512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.00021727700368501246</internalNodes>
          <leafValues>0.09241322427988052 -0.4433886706829071</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.01942354440689087</internalNodes>
          <leafValues>0.3781285881996155 -0.12161610275506973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.009997356683015823</internalNodes>
          <leafValues>-0.13142138719558716 0.3699609339237213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.00048477959353476763</internalNodes>
          <leafValues>-0.4707229435443878 0.08019764721393585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.006896677426993847</internalNodes>
          <leafValues>0.05856940895318985 -0.5908194184303284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.03141404315829277</internalNodes>
          <leafValues>-0.0847274512052536 0.46604403853416443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.0020493497140705585</internalNodes>
          <leafValues>0.2954421043395996 -0.10971680283546448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.04911597818136215</internalNodes>
          <leafValues>-0.05816159397363663 0.5522372722625732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.0014011119492352009</internalNodes>
          <leafValues>0.06749988347291946 -0.5141296982765198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.00243129744194448</internalNodes>
          <leafValues>0.08177178353071213 -0.36816680431365967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.005372464656829834</internalNodes>
          <leafValues>0.22571194171905518 -0.14986799657344818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.0013072320725768805</internalNodes>
          <leafValues>-0.6208528876304626 0.055930718779563904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.008057958446443081</internalNodes>
          <leafValues>0.34050169587135315 -0.10301634669303894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.002971348352730274</internalNodes>
          <leafValues>0.23185478150844574 -0.13417255878448486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.022573238238692284</internalNodes>
          <leafValues>0.3519417345523834 -0.09473657608032227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.01837860979139805</internalNodes>
          <leafValues>-0.08521551638841629 0.43514806032180786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.007427523843944073</internalNodes>
          <leafValues>-0.7847063541412354 0.04951222240924835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0007312264060601592</internalNodes>
          <leafValues>-0.41071680188179016 0.061227623373270035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.0043989201076328754</internalNodes>
          <leafValues>0.16935279965400696 -0.16123345494270325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.002752148313447833</internalNodes>
          <leafValues>-0.12837502360343933 0.2372848391532898</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.1052069664001465</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 191 -0.04221150651574135</internalNodes>
          <leafValues>0.6293712854385376 -0.06632257252931595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.00926535576581955</internalNodes>
          <leafValues>0.3757680356502533 -0.11453096568584442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.012741504237055779</internalNodes>
          <leafValues>0.2227165848016739 -0.19206997752189636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.010298579931259155</internalNodes>
          <leafValues>0.2670733630657196 -0.14565779268741608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0003210612921975553</internalNodes>
          <leafValues>0.15954694151878357 -0.2325175702571869</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.004972823895514011</internalNodes>
          <leafValues>0.2814103960990906 -0.1353800743818283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.0017008822178468108</internalNodes>
          <leafValues>-0.23818016052246094 0.15640221536159515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0021026278845965862</internalNodes>
          <leafValues>0.05393460765480995 -0.6745507717132568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 0.011308813467621803</internalNodes>
          <leafValues>-0.13340583443641663 0.30628371238708496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.009173586964607239</internalNodes>
          <leafValues>-0.10871881991624832 0.30526742339134216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.007007381413131952</internalNodes>
          <leafValues>0.3121837079524994 -0.10295187681913376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.007368574850261211</internalNodes>
          <leafValues>0.2934538424015045 -0.13804341852664948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.010659653693437576</internalNodes>
          <leafValues>-0.48823028802871704 0.07123173773288727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.03606189787387848</internalNodes>
          <leafValues>0.4309607148170471 -0.08090725541114807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.02572472020983696</internalNodes>
          <leafValues>-0.08793958276510239 0.43277275562286377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.06885236501693726</internalNodes>
          <leafValues>0.23808953166007996 -0.1400500237941742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.012407200410962105</internalNodes>
          <leafValues>0.08476648479700089 -0.4432377517223358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0021419492550194263</internalNodes>
          <leafValues>-0.12993450462818146 0.2929415702819824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.0006412402726709843</internalNodes>
          <leafValues>0.04656623303890228 -0.77581387758255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.003886425867676735</internalNodes>
          <leafValues>-0.09041517227888107 0.38726454973220825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.006722206249833107</internalNodes>
          <leafValues>0.25876733660697937 -0.11618459224700928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.0006027430645190179</internalNodes>
          <leafValues>-0.6151024103164673 0.048064444214105606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.01513073593378067</internalNodes>
          <leafValues>-0.09224697202444077 0.34842485189437866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.016592513769865036</internalNodes>
          <leafValues>0.40052470564842224 -0.08002126961946487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.021479660645127296</internalNodes>
          <leafValues>-0.4740770757198334 0.06896957755088806</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.000108268104668241</internalNodes>
          <leafValues>0.18743354082107544 -0.17165528237819672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.0038664578460156918</internalNodes>
          <leafValues>0.058212216943502426 -0.4909036159515381</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.0970611572265625</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 116 -0.014492549002170563</internalNodes>
          <leafValues>0.3148813247680664 -0.16905757784843445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.0004265202733222395</internalNodes>
          <leafValues>-0.27731043100357056 0.18901553750038147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0012447598855942488</internalNodes>
          <leafValues>0.34088796377182007 -0.1339745968580246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.031342167407274246</internalNodes>
          <leafValues>-0.09562726318836212 0.4477061927318573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.004163023550063372</internalNodes>
          <leafValues>0.4389149248600006 -0.09331165254116058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.013735447078943253</internalNodes>
          <leafValues>0.26837897300720215 -0.14877896010875702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.007786514237523079</internalNodes>
          <leafValues>-0.1207684576511383 0.4369930028915405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.0021240846253931522</internalNodes>
          <leafValues>-0.09929053485393524 0.3964060842990875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.15768826007843018</internalNodes>
          <leafValues>0.10499806702136993 -0.3700356185436249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.0013562358217313886</internalNodes>
          <leafValues>0.2651060223579407 -0.13851845264434814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.015311524271965027</internalNodes>
          <leafValues>0.35611727833747864 -0.09620729088783264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0033405194990336895</internalNodes>
          <leafValues>0.08653800934553146 -0.4117238223552704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.003053040709346533</internalNodes>
          <leafValues>0.41630828380584717 -0.07947744429111481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.0012350687757134438</internalNodes>
          <leafValues>0.08189708739519119 -0.3960484564304352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.002464023884385824</internalNodes>
          <leafValues>0.18501682579517365 -0.19121792912483215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.005323509685695171</internalNodes>
          <leafValues>0.28599250316619873 -0.14034725725650787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.0349111333489418</internalNodes>
          <leafValues>0.04607541859149933 -0.7697916626930237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0012072400422766805</internalNodes>
          <leafValues>0.33570411801338196 -0.11074109375476837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.010709773749113083</internalNodes>
          <leafValues>0.29266682267189026 -0.11112361401319504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.03458291292190552</internalNodes>
          <leafValues>0.33076485991477966 -0.09814631938934326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.0009408443584106863</internalNodes>
          <leafValues>0.22364561259746552 -0.14070530235767365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.005379094276577234</internalNodes>
          <leafValues>-0.09348993748426437 0.33224815130233765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.010135007090866566</internalNodes>
          <leafValues>0.2756975591182709 -0.14943017065525055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.015246125869452953</internalNodes>
          <leafValues>0.31604066491127014 -0.09143101423978806</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.00044373481068760157</internalNodes>
          <leafValues>-0.7262657284736633 0.04214972257614136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.004797389730811119</internalNodes>
          <leafValues>-0.1426367312669754 0.21222469210624695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.00492728129029274</internalNodes>
          <leafValues>-0.1383066475391388 0.26911017298698425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.002562739420682192</internalNodes>
          <leafValues>0.07080113142728806 -0.4647245407104492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.032494187355041504</internalNodes>
          <leafValues>0.21002519130706787 -0.1625211238861084</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.1597574949264526</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 180 0.04372790455818176</internalNodes>
          <leafValues>-0.07272224873304367 0.6768110394477844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.005481514148414135</internalNodes>
          <leafValues>-0.21964897215366364 0.2335827499628067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.030799467116594315</internalNodes>
          <leafValues>-0.09415538609027863 0.490591824054718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.012078138068318367</internalNodes>
          <leafValues>0.2858200967311859 -0.14193490147590637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.02874629572033882</internalNodes>
          <leafValues>0.4599517285823822 -0.08108186721801758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.04623609408736229</internalNodes>
          <leafValues>-0.10472368448972702 0.3394230902194977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.0029003098607063293</internalNodes>
          <leafValues>0.36336472630500793 -0.09325911849737167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.015748439356684685</internalNodes>
          <leafValues>0.3570164442062378 -0.08998850733041763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.0019630813039839268</internalNodes>
          <leafValues>-0.5415701270103455 0.0657343715429306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0011169544886797667</internalNodes>
          <leafValues>-0.539094090461731 0.052456989884376526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 2.1560419554589316e-05</internalNodes>
          <leafValues>-0.2149113118648529 0.1362902969121933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.0031012529507279396</internalNodes>
          <leafValues>0.22359593212604523 -0.12868154048919678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.07799479365348816</internalNodes>
          <leafValues>-0.5326473712921143 0.06695270538330078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.019666582345962524</internalNodes>
          <leafValues>0.28626322746276855 -0.11548875272274017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.0009487137431278825</internalNodes>
          <leafValues>0.09537914395332336 -0.305025190114975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.023276161402463913</internalNodes>
          <leafValues>-0.08632805943489075 0.3504386842250824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.06808894872665405</internalNodes>
          <leafValues>-0.6396222114562988 0.050006601959466934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.010212372988462448</internalNodes>
          <leafValues>-0.08998113125562668 0.39196476340293884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 0.05738670378923416</internalNodes>
          <leafValues>0.0373200960457325 -0.8322181701660156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0023016827180981636</internalNodes>
          <leafValues>0.2524756193161011 -0.10438686609268188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.013309067115187645</internalNodes>
          <leafValues>-0.6312792897224426 0.04494785889983177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.0029334002174437046</internalNodes>
          <leafValues>0.23284733295440674 -0.11529477685689926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.01267538033425808</internalNodes>
          <leafValues>0.26973897218704224 -0.10101492702960968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.008734259754419327</internalNodes>
          <leafValues>-0.05891776829957962 0.46436604857444763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.024891208857297897</internalNodes>
          <leafValues>0.32985520362854004 -0.07624703645706177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.010013040155172348</internalNodes>
          <leafValues>0.09563571959733963 -0.2926912009716034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.0002116717369062826</internalNodes>
          <leafValues>0.09260193258523941 -0.27707430720329285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.004172372631728649</internalNodes>
          <leafValues>-0.06398843228816986 0.42849504947662354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.00160130113363266</internalNodes>
          <leafValues>0.06084080785512924 -0.4662477672100067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.004130837973207235</internalNodes>
          <leafValues>0.20342330634593964 -0.1307050883769989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.07225126028060913</internalNodes>
          <leafValues>-0.05902399495244026 0.43767374753952026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.002350544324144721</internalNodes>
          <leafValues>0.21427881717681885 -0.12331347912549973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.007687648758292198</internalNodes>
          <leafValues>-0.10869801789522171 0.24992261826992035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0014876695349812508</internalNodes>
          <leafValues>-0.11197362095117569 0.23412206768989563</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.1203664541244507</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 114 -0.0019126085098832846</internalNodes>
          <leafValues>0.19564983248710632 -0.21309304237365723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.0345054529607296</internalNodes>
          <leafValues>-0.0832955539226532 0.505694568157196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.015058893710374832</internalNodes>
          <leafValues>0.2591423988342285 -0.14822790026664734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.02318185567855835</internalNodes>
          <leafValues>0.38698863983154297 -0.08745382726192474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0012151001719757915</internalNodes>
          <leafValues>-0.2332373559474945 0.14601542055606842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.010081569664180279</internalNodes>
          <leafValues>-0.631556510925293 0.04883595556020737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.005443626083433628</internalNodes>
          <leafValues>0.4423709809780121 -0.07943673431873322</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.006077639292925596</internalNodes>
          <leafValues>0.06939653307199478 -0.4929294288158417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.012385008856654167</internalNodes>
          <leafValues>-0.1358037143945694 0.25286930799484253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.04452461004257202</internalNodes>
          <leafValues>0.4269295036792755 -0.08047426491975784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.005689600016921759</internalNodes>
          <leafValues>0.2659120559692383 -0.11293195188045502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.001103270798921585</internalNodes>
          <leafValues>0.048220328986644745 -0.6134530305862427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.0005839799996465445</internalNodes>
          <leafValues>0.08782391995191574 -0.30799421668052673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.10110858082771301</internalNodes>
          <leafValues>-0.588557243347168 0.045665573328733444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.010681753978133202</internalNodes>
          <leafValues>0.31329065561294556 -0.09303363412618637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.009327741339802742</internalNodes>
          <leafValues>-0.5438333749771118 0.050917383283376694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.000956754432991147</internalNodes>
          <leafValues>0.2767837941646576 -0.10451586544513702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.0032771951518952847</internalNodes>
          <leafValues>0.0889906957745552 -0.30426540970802307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.0044306619092822075</internalNodes>
          <leafValues>0.1804562360048294 -0.14140015840530396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.01140608824789524</internalNodes>
          <leafValues>-0.08085691183805466 0.3962779641151428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.0004613589553628117</internalNodes>
          <leafValues>0.052148520946502686 -0.5405027270317078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.052446119487285614</internalNodes>
          <leafValues>-0.7411074638366699 0.030406350269913673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.01599282957613468</internalNodes>
          <leafValues>0.21040423214435577 -0.12046942859888077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 0.01970314420759678</internalNodes>
          <leafValues>-0.12465186417102814 0.2529298663139343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.010382511653006077</internalNodes>
          <leafValues>-0.13030783832073212 0.20349086821079254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.017357684671878815</internalNodes>
          <leafValues>-0.5268195271492004 0.05063965916633606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.0039199828170239925</internalNodes>
          <leafValues>0.17702405154705048 -0.14639607071876526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.05434419587254524</internalNodes>
          <leafValues>-0.6466558575630188 0.03976711630821228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.03764699772000313</internalNodes>
          <leafValues>0.5445578694343567 -0.05382854491472244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.0008796341717243195</internalNodes>
          <leafValues>0.11112114042043686 -0.2387113720178604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.0008683709893375635</internalNodes>
          <leafValues>0.07397368550300598 -0.35124894976615906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.0051701851189136505</internalNodes>
          <leafValues>0.4744017422199249 -0.0551479309797287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.0004877179744653404</internalNodes>
          <leafValues>0.2003571093082428 -0.12933441996574402</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>8 15 2 1 -1.0</_>
        <_>9 15 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 19 2 1 -1.0</_>
        <_>2 19 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 19 2 1 -1.0</_>
        <_>12 19 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 2 2 -1.0</_>
        <_>3 4 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 7 2 2 -1.0</_>
        <_>19 7 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 17 2 3 -1.0</_>
        <_>18 17 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 6 -1.0</_>
        <_>9 11 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 10 -1.0</_>
        <_>19 10 1 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 4 2 11 -1.0</_>
        <_>19 4 1 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 2 12 -1.0</_>
        <_>3 8 1 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 16 -1.0</_>
        <_>9 0 1 16 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 4 1 -1.0</_>
        <_>2 14 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 4 1 -1.0</_>
        <_>10 18 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 19 4 1 -1.0</_>
        <_>3 19 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 19 4 1 -1.0</_>
        <_>14 19 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 18 4 2 -1.0</_>
        <_>16 18 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 4 4 -1.0</_>
        <_>13 13 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 15 4 4 -1.0</_>
        <_>17 15 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 4 5 -1.0</_>
        <_>2 14 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 14 4 5 -1.0</_>
        <_>17 14 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 4 5 -1.0</_>
        <_>10 15 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 4 8 -1.0</_>
        <_>18 8 2 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 4 9 -1.0</_>
        <_>18 9 2 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 4 15 -1.0</_>
        <_>2 3 2 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 6 1 -1.0</_>
        <_>7 19 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 6 2 -1.0</_>
        <_>4 2 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 6 2 -1.0</_>
        <_>9 14 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 6 3 -1.0</_>
        <_>6 17 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 6 4 -1.0</_>
        <_>4 4 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 6 4 -1.0</_>
        <_>8 12 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 3 6 5 -1.0</_>
        <_>16 3 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 6 6 -1.0</_>
        <_>17 14 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 6 7 -1.0</_>
        <_>17 2 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 6 10 -1.0</_>
        <_>17 7 3 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 8 3 -1.0</_>
        <_>15 4 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 8 4 -1.0</_>
        <_>9 16 4 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 8 16 -1.0</_>
        <_>14 2 4 16 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 12 1 -1.0</_>
        <_>10 13 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 12 1 -1.0</_>
        <_>10 19 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 14 3 -1.0</_>
        <_>13 14 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 16 4 -1.0</_>
        <_>10 15 8 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 13 16 7 -1.0</_>
        <_>11 13 8 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 1 2 -1.0</_>
        <_>9 15 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 1 4 -1.0</_>
        <_>6 18 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 1 6 -1.0</_>
        <_>12 3 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 1 18 -1.0</_>
        <_>4 9 1 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 2 -1.0</_>
        <_>10 1 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 16 2 4 -1.0</_>
        <_>3 18 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 16 2 4 -1.0</_>
        <_>15 18 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 2 6 -1.0</_>
        <_>11 11 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 2 6 -1.0</_>
        <_>1 14 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 2 12 -1.0</_>
        <_>16 11 2 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 18 3 2 -1.0</_>
        <_>15 19 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 3 6 -1.0</_>
        <_>6 3 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 10 -1.0</_>
        <_>2 11 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 18 -1.0</_>
        <_>7 10 3 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 20 -1.0</_>
        <_>10 10 3 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 4 2 -1.0</_>
        <_>8 2 4 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 4 6 -1.0</_>
        <_>3 12 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 4 10 -1.0</_>
        <_>14 12 4 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 4 18 -1.0</_>
        <_>10 9 4 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 5 2 -1.0</_>
        <_>4 1 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 5 6 -1.0</_>
        <_>14 13 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 5 8 -1.0</_>
        <_>1 9 5 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 5 10 -1.0</_>
        <_>2 12 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 18 6 2 -1.0</_>
        <_>4 19 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 6 6 -1.0</_>
        <_>8 17 6 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 7 2 -1.0</_>
        <_>0 8 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 7 6 -1.0</_>
        <_>9 12 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 7 10 -1.0</_>
        <_>0 11 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 8 2 -1.0</_>
        <_>1 9 8 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 2 -1.0</_>
        <_>4 1 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 9 6 -1.0</_>
        <_>2 12 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 9 8 -1.0</_>
        <_>5 11 9 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 9 16 -1.0</_>
        <_>10 9 9 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 11 2 -1.0</_>
        <_>8 19 11 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 18 -1.0</_>
        <_>2 9 12 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 13 2 -1.0</_>
        <_>6 15 13 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 14 8 -1.0</_>
        <_>4 16 14 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 15 16 -1.0</_>
        <_>3 9 15 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 16 16 -1.0</_>
        <_>2 11 16 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 17 10 -1.0</_>
        <_>1 11 17 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 3 1 -1.0</_>
        <_>1 2 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 3 1 -1.0</_>
        <_>1 9 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 3 1 -1.0</_>
        <_>10 18 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 19 3 1 -1.0</_>
        <_>8 19 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 2 -1.0</_>
        <_>3 2 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 3 2 -1.0</_>
        <_>1 5 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 3 2 -1.0</_>
        <_>7 11 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 3 3 -1.0</_>
        <_>17 5 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 9 3 3 -1.0</_>
        <_>18 9 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 3 3 -1.0</_>
        <_>11 17 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 4 -1.0</_>
        <_>1 1 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 3 4 -1.0</_>
        <_>1 4 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 3 5 -1.0</_>
        <_>2 1 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 5 -1.0</_>
        <_>3 2 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 6 -1.0</_>
        <_>3 2 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 6 -1.0</_>
        <_>18 2 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 3 7 -1.0</_>
        <_>16 2 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 3 7 -1.0</_>
        <_>11 12 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 8 -1.0</_>
        <_>9 10 1 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 9 -1.0</_>
        <_>1 1 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 10 -1.0</_>
        <_>18 2 1 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 3 10 -1.0</_>
        <_>2 4 1 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 12 -1.0</_>
        <_>8 1 1 12 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 3 15 -1.0</_>
        <_>1 3 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 15 -1.0</_>
        <_>8 5 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 17 -1.0</_>
        <_>10 2 1 17 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 3 18 -1.0</_>
        <_>1 2 1 18 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 6 1 -1.0</_>
        <_>2 6 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 19 6 1 -1.0</_>
        <_>8 19 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 17 6 2 -1.0</_>
        <_>11 17 2 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 4 -1.0</_>
        <_>15 1 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 6 4 -1.0</_>
        <_>2 15 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 6 5 -1.0</_>
        <_>2 15 2 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 6 6 -1.0</_>
        <_>2 13 2 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 6 8 -1.0</_>
        <_>16 10 2 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 9 -1.0</_>
        <_>8 6 2 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 6 9 -1.0</_>
        <_>2 8 2 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 13 -1.0</_>
        <_>16 6 2 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 6 14 -1.0</_>
        <_>11 4 2 14 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 9 1 -1.0</_>
        <_>4 3 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 9 2 -1.0</_>
        <_>14 12 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 9 4 -1.0</_>
        <_>5 3 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 9 4 -1.0</_>
        <_>13 3 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 9 4 -1.0</_>
        <_>8 11 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 9 6 -1.0</_>
        <_>4 3 3 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 9 8 -1.0</_>
        <_>4 6 3 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 9 8 -1.0</_>
        <_>14 8 3 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 9 9 -1.0</_>
        <_>3 8 3 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 12 1 -1.0</_>
        <_>10 13 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 12 1 -1.0</_>
        <_>4 19 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 12 4 -1.0</_>
        <_>4 8 4 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 12 6 -1.0</_>
        <_>12 5 4 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 15 4 -1.0</_>
        <_>9 3 5 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 18 1 -1.0</_>
        <_>7 4 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 19 18 1 -1.0</_>
        <_>8 19 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 18 9 -1.0</_>
        <_>8 2 6 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 18 13 -1.0</_>
        <_>6 2 6 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 3 -1.0</_>
        <_>9 10 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 2 3 -1.0</_>
        <_>9 17 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 3 -1.0</_>
        <_>9 5 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 3 3 -1.0</_>
        <_>5 15 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 3 -1.0</_>
        <_>10 15 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 3 9 -1.0</_>
        <_>2 14 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 17 4 3 -1.0</_>
        <_>4 18 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 5 3 -1.0</_>
        <_>7 4 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 5 3 -1.0</_>
        <_>10 7 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 5 3 -1.0</_>
        <_>6 14 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 5 9 -1.0</_>
        <_>0 9 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 5 9 -1.0</_>
        <_>2 14 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 3 -1.0</_>
        <_>6 6 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 6 3 -1.0</_>
        <_>9 10 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 6 3 -1.0</_>
        <_>4 13 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 6 9 -1.0</_>
        <_>2 13 6 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 7 3 -1.0</_>
        <_>8 1 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 17 7 3 -1.0</_>
        <_>7 18 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 7 12 -1.0</_>
        <_>13 5 7 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 8 3 -1.0</_>
        <_>5 1 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 8 3 -1.0</_>
        <_>4 8 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 8 3 -1.0</_>
        <_>8 15 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 8 3 -1.0</_>
        <_>3 16 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 8 3 -1.0</_>
        <_>5 17 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 8 9 -1.0</_>
        <_>0 9 8 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 8 9 -1.0</_>
        <_>11 14 8 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 3 -1.0</_>
        <_>5 1 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 3 -1.0</_>
        <_>6 1 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 9 3 -1.0</_>
        <_>9 5 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 15 9 3 -1.0</_>
        <_>4 16 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 9 6 -1.0</_>
        <_>0 15 9 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 10 3 -1.0</_>
        <_>4 1 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 10 3 -1.0</_>
        <_>9 17 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 17 10 3 -1.0</_>
        <_>5 18 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 11 3 -1.0</_>
        <_>5 1 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 11 3 -1.0</_>
        <_>2 6 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 11 3 -1.0</_>
        <_>8 9 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 11 3 -1.0</_>
        <_>2 13 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 11 3 -1.0</_>
        <_>8 13 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 11 3 -1.0</_>
        <_>8 14 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 3 -1.0</_>
        <_>2 1 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 12 3 -1.0</_>
        <_>4 8 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 12 3 -1.0</_>
        <_>1 11 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 12 3 -1.0</_>
        <_>5 11 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 13 3 -1.0</_>
        <_>0 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 13 3 -1.0</_>
        <_>2 12 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 13 3 -1.0</_>
        <_>1 16 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 14 3 -1.0</_>
        <_>3 6 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 14 3 -1.0</_>
        <_>4 8 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 14 3 -1.0</_>
        <_>0 10 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 14 3 -1.0</_>
        <_>3 12 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 14 3 -1.0</_>
        <_>2 16 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 15 3 -1.0</_>
        <_>1 7 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 16 3 -1.0</_>
        <_>2 2 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 16 3 -1.0</_>
        <_>2 5 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 16 3 -1.0</_>
        <_>0 9 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 16 3 -1.0</_>
        <_>0 13 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 16 3 -1.0</_>
        <_>1 15 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 18 3 -1.0</_>
        <_>2 10 18 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 18 3 -1.0</_>
        <_>2 18 18 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 20 3 -1.0</_>
        <_>0 14 20 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 2 4 -1.0</_>
        <_>17 1 1 2 2.0</_>
        <_>16 3 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 3 2 4 -1.0</_>
        <_>18 3 1 2 2.0</_>
        <_>17 5 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 2 4 -1.0</_>
        <_>12 11 1 2 2.0</_>
        <_>11 13 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 2 4 -1.0</_>
        <_>10 16 1 2 2.0</_>
        <_>9 18 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 4 2 6 -1.0</_>
        <_>19 4 1 3 2.0</_>
        <_>18 7 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 6 -1.0</_>
        <_>10 13 1 3 2.0</_>
        <_>9 16 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 12 -1.0</_>
        <_>1 2 1 6 2.0</_>
        <_>0 8 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 2 16 -1.0</_>
        <_>18 4 1 8 2.0</_>
        <_>17 12 1 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 20 -1.0</_>
        <_>1 0 1 10 2.0</_>
        <_>0 10 1 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 4 10 -1.0</_>
        <_>18 2 2 5 2.0</_>
        <_>16 7 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 4 10 -1.0</_>
        <_>2 6 2 5 2.0</_>
        <_>0 11 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 4 12 -1.0</_>
        <_>18 1 2 6 2.0</_>
        <_>16 7 2 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 4 12 -1.0</_>
        <_>2 3 2 6 2.0</_>
        <_>0 9 2 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 6 -1.0</_>
        <_>17 3 3 3 2.0</_>
        <_>14 6 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 6 6 -1.0</_>
        <_>17 13 3 3 2.0</_>
        <_>14 16 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 6 10 -1.0</_>
        <_>4 2 3 5 2.0</_>
        <_>1 7 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 6 14 -1.0</_>
        <_>3 1 3 7 2.0</_>
        <_>0 8 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 14 -1.0</_>
        <_>17 4 3 7 2.0</_>
        <_>14 11 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 6 14 -1.0</_>
        <_>17 5 3 7 2.0</_>
        <_>14 12 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 8 10 -1.0</_>
        <_>4 7 4 5 2.0</_>
        <_>0 12 4 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 4 -1.0</_>
        <_>5 0 5 2 2.0</_>
        <_>0 2 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 8 -1.0</_>
        <_>10 7 9 4 2.0</_>
        <_>1 11 9 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 18 10 -1.0</_>
        <_>11 9 9 5 2.0</_>
        <_>2 14 9 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 18 10 -1.0</_>
        <_>9 10 9 5 2.0</_>
        <_>0 15 9 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
