<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9979609819015224</minHitRate>
    <maxFalseAlarm>0.609464621035367</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>24</maxWeakCount>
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
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.1835885047912598</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 95 0.0007423715433105826</internalNodes>
          <leafValues>-0.37337711453437805 0.7129393219947815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.009377897717058659</internalNodes>
          <leafValues>-0.4984135329723358 0.424957811832428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.018412966281175613</internalNodes>
          <leafValues>0.4405667781829834 -0.4029485583305359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0011713106650859118</internalNodes>
          <leafValues>0.5487082600593567 -0.24360722303390503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0007717792177572846</internalNodes>
          <leafValues>-0.27896884083747864 0.6415472030639648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.004767700098454952</internalNodes>
          <leafValues>0.2439311146736145 -0.539501428604126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.008052783086895943</internalNodes>
          <leafValues>0.5554714798927307 -0.22460898756980896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.0325530506670475</internalNodes>
          <leafValues>-0.18567578494548798 0.6432027816772461</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.3806755542755127</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 95 0.0005611379165202379</internalNodes>
          <leafValues>-0.39078184962272644 0.6044197082519531</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.03100450336933136</internalNodes>
          <leafValues>-0.3734825849533081 0.5106632709503174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.001991887576878071</internalNodes>
          <leafValues>-0.35522007942199707 0.42428553104400635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0017752868589013815</internalNodes>
          <leafValues>-0.4431093633174896 0.3216620683670044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.037500061094760895</internalNodes>
          <leafValues>-0.29565000534057617 0.48524215817451477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0015111620305106044</internalNodes>
          <leafValues>0.39960914850234985 -0.3515387177467346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.0003032191889360547</internalNodes>
          <leafValues>-0.5552640557289124 0.2148803472518921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0005705186049453914</internalNodes>
          <leafValues>0.552941083908081 -0.2270900309085846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.006863183807581663</internalNodes>
          <leafValues>0.6602708697319031 -0.1485118418931961</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.36915123462677</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 202 0.003152084071189165</internalNodes>
          <leafValues>-0.24387520551681519 0.6399925947189331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.002012773882597685</internalNodes>
          <leafValues>-0.22168758511543274 0.5673155188560486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.04975397139787674</internalNodes>
          <leafValues>-0.3261338174343109 0.4047655463218689</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.009356996044516563</internalNodes>
          <leafValues>0.41989415884017944 -0.3291504383087158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.033292971551418304</internalNodes>
          <leafValues>-0.34031516313552856 0.3568460941314697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0012200474739074707</internalNodes>
          <leafValues>0.3282550275325775 -0.385204017162323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.004149600863456726</internalNodes>
          <leafValues>-0.1940673142671585 0.570162832736969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.018876412883400917</internalNodes>
          <leafValues>0.6194534301757812 -0.1663038581609726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.010434113442897797</internalNodes>
          <leafValues>-0.28728508949279785 0.42507070302963257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.01154678501188755</internalNodes>
          <leafValues>0.588694155216217 -0.20581799745559692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.005048315040767193</internalNodes>
          <leafValues>-0.21352244913578033 0.4714198410511017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.006572263315320015</internalNodes>
          <leafValues>-0.6662499904632568 0.1621081680059433</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.4371750354766846</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 113 -0.0032806009985506535</internalNodes>
          <leafValues>0.35973140597343445 -0.3747343420982361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.009561705403029919</internalNodes>
          <leafValues>0.3203623294830322 -0.4099740982055664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.025832507759332657</internalNodes>
          <leafValues>0.6358858346939087 -0.19549965858459473</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.013134634122252464</internalNodes>
          <leafValues>0.3400231599807739 -0.36116617918014526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.008750848472118378</internalNodes>
          <leafValues>0.4773053824901581 -0.2033575475215912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0005785845569334924</internalNodes>
          <leafValues>-0.20604494214057922 0.4802592694759369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.00423917081207037</internalNodes>
          <leafValues>-0.6359772682189941 0.183510422706604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.001026093028485775</internalNodes>
          <leafValues>0.5931686162948608 -0.20950652658939362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.0082872174680233</internalNodes>
          <leafValues>-0.12880632281303406 0.6997967958450317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.0031576910987496376</internalNodes>
          <leafValues>-0.2946072518825531 0.3179572820663452</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.0023728730157017708</internalNodes>
          <leafValues>0.44639962911605835 -0.20772777497768402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.21319326758384705</internalNodes>
          <leafValues>-0.17818830907344818 0.5021218061447144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0007722267764620483</internalNodes>
          <leafValues>-0.2129824012517929 0.41859108209609985</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.2389755249023438</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 147 -0.013496736995875835</internalNodes>
          <leafValues>0.3613715171813965 -0.3659861981868744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.015215732157230377</internalNodes>
          <leafValues>-0.38300392031669617 0.3332824110984802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.08932806551456451</internalNodes>
          <leafValues>-0.2184838503599167 0.4292871356010437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.01815282739698887</internalNodes>
          <leafValues>0.40383094549179077 -0.2634003460407257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.0012727660359814763</internalNodes>
          <leafValues>-0.2047857791185379 0.4610362648963928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.020022060722112656</internalNodes>
          <leafValues>0.4337525963783264 -0.21527720987796783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.04778385907411575</internalNodes>
          <leafValues>0.14634236693382263 -0.7502576112747192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.002612318377941847</internalNodes>
          <leafValues>0.31837859749794006 -0.284623384475708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.001010144711472094</internalNodes>
          <leafValues>-0.195994034409523 0.4428487718105316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.030195945873856544</internalNodes>
          <leafValues>-0.23269249498844147 0.36332517862319946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.10608390718698502</internalNodes>
          <leafValues>0.508735179901123 -0.17321397364139557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.0014317268505692482</internalNodes>
          <leafValues>-0.24712300300598145 0.35763368010520935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.000679562333971262</internalNodes>
          <leafValues>-0.7470667958259583 0.12091809511184692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.0041751922108232975</internalNodes>
          <leafValues>0.41363731026649475 -0.21005703508853912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.06088970974087715</internalNodes>
          <leafValues>-0.1946418434381485 0.39580783247947693</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.573341727256775</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 31 -0.007275176700204611</internalNodes>
          <leafValues>0.25037696957588196 -0.5439503788948059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.012144430540502071</internalNodes>
          <leafValues>-0.27129513025283813 0.41395241022109985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.003312817309051752</internalNodes>
          <leafValues>0.4134052097797394 -0.2717438042163849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0004976274212822318</internalNodes>
          <leafValues>0.16691316664218903 -0.6935457587242126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.003973024897277355</internalNodes>
          <leafValues>-0.261124849319458 0.40191543102264404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.031440459191799164</internalNodes>
          <leafValues>-0.6790246963500977 0.16603854298591614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.11467646062374115</internalNodes>
          <leafValues>0.3558913469314575 -0.2910713255405426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.011458825320005417</internalNodes>
          <leafValues>-0.2665787935256958 0.39968782663345337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.004300177097320557</internalNodes>
          <leafValues>0.39940956234931946 -0.2066110223531723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.0021895256359130144</internalNodes>
          <leafValues>-0.7381435632705688 0.13521364331245422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.001262029865756631</internalNodes>
          <leafValues>0.39096975326538086 -0.21977370977401733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.00034913726267404854</internalNodes>
          <leafValues>-0.6925020813941956 0.12431894242763519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.0012303499970585108</internalNodes>
          <leafValues>0.4067343771457672 -0.2200259417295456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.008360631763935089</internalNodes>
          <leafValues>-0.17904235422611237 0.44828560948371887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.05760740488767624</internalNodes>
          <leafValues>-0.7317847609519958 0.1206539198756218</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2108423709869385</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 90 0.03245123475790024</internalNodes>
          <leafValues>-0.3804192841053009 0.33203890919685364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.014511436223983765</internalNodes>
          <leafValues>-0.4099331498146057 0.2666204273700714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.004852340091019869</internalNodes>
          <leafValues>-0.23339717090129852 0.4607785940170288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.0667458102107048</internalNodes>
          <leafValues>-0.2024151086807251 0.49875468015670776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0012224309612065554</internalNodes>
          <leafValues>-0.6203383803367615 0.15419751405715942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.036033958196640015</internalNodes>
          <leafValues>-0.3089394271373749 0.2883954644203186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.0016525695100426674</internalNodes>
          <leafValues>-0.2152116894721985 0.400183767080307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 0.005465419963002205</internalNodes>
          <leafValues>-0.2552308440208435 0.3316554129123688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.04166606441140175</internalNodes>
          <leafValues>-0.30190151929855347 0.28026318550109863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.09582265466451645</internalNodes>
          <leafValues>0.37774658203125 -0.25500690937042236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0007200907566584647</internalNodes>
          <leafValues>-0.19961963593959808 0.39759528636932373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0012122897896915674</internalNodes>
          <leafValues>0.12314638495445251 -0.7583603262901306</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.4225267171859741</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 35 -0.00937269814312458</internalNodes>
          <leafValues>0.2610083222389221 -0.5115922093391418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.0011218246072530746</internalNodes>
          <leafValues>0.33934924006462097 -0.36735308170318604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.010358676314353943</internalNodes>
          <leafValues>-0.31144222617149353 0.3625204265117645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.0354243665933609</internalNodes>
          <leafValues>0.5039247274398804 -0.2089587301015854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0034209275618195534</internalNodes>
          <leafValues>0.4411916136741638 -0.2396031767129898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.0009572569979354739</internalNodes>
          <leafValues>0.14889292418956757 -0.7279175519943237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.022383851930499077</internalNodes>
          <leafValues>-0.28274965286254883 0.33360010385513306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0008491163607686758</internalNodes>
          <leafValues>0.15577903389930725 -0.5720646381378174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.007551104295998812</internalNodes>
          <leafValues>0.28303614258766174 -0.31784725189208984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0006856962572783232</internalNodes>
          <leafValues>-0.5897775292396545 0.15058760344982147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.003275318769738078</internalNodes>
          <leafValues>0.33866941928863525 -0.2655869424343109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.0037635616026818752</internalNodes>
          <leafValues>-0.17043767869472504 0.5477561354637146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.0010017348686233163</internalNodes>
          <leafValues>-0.6478779315948486 0.15248800814151764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.0036050076596438885</internalNodes>
          <leafValues>0.4341832995414734 -0.21974189579486847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.002564756665378809</internalNodes>
          <leafValues>0.5505141019821167 -0.14618338644504547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.0013588984729722142</internalNodes>
          <leafValues>-0.1633286029100418 0.4778746962547302</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.3971542119979858</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 214 -0.01074286736547947</internalNodes>
          <leafValues>0.2626829445362091 -0.4209469258785248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.050323739647865295</internalNodes>
          <leafValues>-0.2592543661594391 0.3759302496910095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.0016028255922719836</internalNodes>
          <leafValues>-0.22918064892292023 0.3896571695804596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 0.0006471590022556484</internalNodes>
          <leafValues>0.1598118245601654 -0.5551247596740723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.006304287351667881</internalNodes>
          <leafValues>0.47757065296173096 -0.18646860122680664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 7.036796159809455e-05</internalNodes>
          <leafValues>-0.5951623320579529 0.16167142987251282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.010716957971453667</internalNodes>
          <leafValues>-0.19580163061618805 0.45446380972862244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.06544364988803864</internalNodes>
          <leafValues>-0.363137811422348 0.2694677710533142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.0010388341033831239</internalNodes>
          <leafValues>-0.22520260512828827 0.3916732966899872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.0033605843782424927</internalNodes>
          <leafValues>0.16991230845451355 -0.5581055879592896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0005940817063674331</internalNodes>
          <leafValues>0.11135828495025635 -0.7050620913505554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.007214033044874668</internalNodes>
          <leafValues>0.4321378767490387 -0.18566222488880157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.009467396885156631</internalNodes>
          <leafValues>0.6034996509552002 -0.1252586841583252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.00968451239168644</internalNodes>
          <leafValues>-0.19194816052913666 0.46815258264541626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.015697218477725983</internalNodes>
          <leafValues>-0.13406077027320862 0.5342451930046082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.0052813091315329075</internalNodes>
          <leafValues>-0.13574892282485962 0.5126515030860901</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.048656027764081955</internalNodes>
          <leafValues>-0.6538364291191101 0.11299098283052444</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.383259892463684</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 90 0.07469610869884491</internalNodes>
          <leafValues>-0.18707160651683807 0.5147757530212402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.004187176004052162</internalNodes>
          <leafValues>0.44013771414756775 -0.19593924283981323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.08749649673700333</internalNodes>
          <leafValues>-0.2008439004421234 0.5210149884223938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.007679018657654524</internalNodes>
          <leafValues>-0.3596743047237396 0.34560179710388184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.0010281784925609827</internalNodes>
          <leafValues>-0.268665075302124 0.33170565962791443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.07271808385848999</internalNodes>
          <leafValues>0.61589115858078 -0.14328382909297943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.0178341306746006</internalNodes>
          <leafValues>-0.2969135046005249 0.29441389441490173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0024907200131565332</internalNodes>
          <leafValues>0.32516616582870483 -0.26731076836586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.034910187125205994</internalNodes>
          <leafValues>-0.8197282552719116 0.10110073536634445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.007466798182576895</internalNodes>
          <leafValues>-0.2714238464832306 0.29357755184173584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.005719139706343412</internalNodes>
          <leafValues>-0.6277915835380554 0.12900623679161072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.0005151232471689582</internalNodes>
          <leafValues>0.3700614869594574 -0.20929750800132751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 0.035607825964689255</internalNodes>
          <leafValues>-0.1274799257516861 0.5227503776550293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.011506104841828346</internalNodes>
          <leafValues>0.4253546893596649 -0.1797069013118744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.005240695551037788</internalNodes>
          <leafValues>0.39773985743522644 -0.15544356405735016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.162343829870224</internalNodes>
          <leafValues>-0.19254519045352936 0.3512892723083496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.005364514887332916</internalNodes>
          <leafValues>0.23259010910987854 -0.28173574805259705</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0020101077388972044</internalNodes>
          <leafValues>-0.6627656817436218 0.09027780592441559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.007691194303333759</internalNodes>
          <leafValues>0.48528045415878296 -0.1509130597114563</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3403806686401367</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 121 -0.00472680851817131</internalNodes>
          <leafValues>-0.6472111940383911 0.14964278042316437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.01864544302225113</internalNodes>
          <leafValues>0.27893882989883423 -0.3267010748386383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.030453070998191833</internalNodes>
          <leafValues>-0.16430872678756714 0.5766546726226807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.005480485036969185</internalNodes>
          <leafValues>0.35083213448524475 -0.2514018416404724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0005755675956606865</internalNodes>
          <leafValues>-0.25150179862976074 0.378515362739563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.01685854233801365</internalNodes>
          <leafValues>-0.19649025797843933 0.4139326214790344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.004791049286723137</internalNodes>
          <leafValues>0.13015852868556976 -0.6326442360877991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.006208642385900021</internalNodes>
          <leafValues>-0.4396228790283203 0.15741829574108124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.0005277550080791116</internalNodes>
          <leafValues>0.2879381775856018 -0.24730730056762695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.001164139132015407</internalNodes>
          <leafValues>0.36093127727508545 -0.19035059213638306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0009258829522877932</internalNodes>
          <leafValues>-0.18953131139278412 0.4784983694553375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.10034129023551941</internalNodes>
          <leafValues>0.2937358617782593 -0.245986208319664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.11176511645317078</internalNodes>
          <leafValues>-0.26993581652641296 0.32155555486679077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.03730751946568489</internalNodes>
          <leafValues>-0.2327544391155243 0.33146682381629944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.014288274571299553</internalNodes>
          <leafValues>0.21363268792629242 -0.36174386739730835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.010813024826347828</internalNodes>
          <leafValues>-0.26202452182769775 0.27040335536003113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.02142992615699768</internalNodes>
          <leafValues>0.09715811908245087 -0.7147615551948547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.00395413301885128</internalNodes>
          <leafValues>0.31678780913352966 -0.21470405161380768</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.0011563345324248075</internalNodes>
          <leafValues>0.11083289980888367 -0.6868839263916016</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3018465042114258</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 199 -0.0038198214024305344</internalNodes>
          <leafValues>0.5014913082122803 -0.16842953860759735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.001078723929822445</internalNodes>
          <leafValues>0.3610876500606537 -0.21521392464637756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.004614295903593302</internalNodes>
          <leafValues>0.19893988966941833 -0.4491058886051178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.025426480919122696</internalNodes>
          <leafValues>-0.21641071140766144 0.3795153498649597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.003733535995706916</internalNodes>
          <leafValues>-0.6604882478713989 0.12855330109596252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.03150338679552078</internalNodes>
          <leafValues>-0.17299185693264008 0.473859965801239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.000563526526093483</internalNodes>
          <leafValues>-0.26183396577835083 0.291702538728714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.001313432352617383</internalNodes>
          <leafValues>-0.1517869085073471 0.4723961055278778</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.003043921198695898</internalNodes>
          <leafValues>0.1412738859653473 -0.5631548166275024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.014544524252414703</internalNodes>
          <leafValues>0.183791846036911 -0.38100728392601013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.004394412972033024</internalNodes>
          <leafValues>0.41444718837738037 -0.17548970878124237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.02188621275126934</internalNodes>
          <leafValues>0.36842235922813416 -0.22050081193447113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0013329815119504929</internalNodes>
          <leafValues>0.6345612406730652 -0.10123313218355179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.0023040277883410454</internalNodes>
          <leafValues>0.4933818280696869 -0.11379411071538925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.001832800218835473</internalNodes>
          <leafValues>0.15396854281425476 -0.43724876642227173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.0005477621452882886</internalNodes>
          <leafValues>-0.15790484845638275 0.3857305943965912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.0007339433068409562</internalNodes>
          <leafValues>-0.6039016842842102 0.09303142875432968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.001571054570376873</internalNodes>
          <leafValues>-0.17705479264259338 0.33872970938682556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.007291015237569809</internalNodes>
          <leafValues>0.29761120676994324 -0.1934487521648407</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.403570294380188</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 83 0.04058517515659332</internalNodes>
          <leafValues>-0.2600294351577759 0.332072913646698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.004070982336997986</internalNodes>
          <leafValues>-0.22476433217525482 0.3654838502407074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.042935751378536224</internalNodes>
          <leafValues>-0.25678810477256775 0.2813118100166321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.014078442007303238</internalNodes>
          <leafValues>-0.22456279397010803 0.3649318814277649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.0007430000696331263</internalNodes>
          <leafValues>-0.48736971616744995 0.14553406834602356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.0033550062216818333</internalNodes>
          <leafValues>0.32988396286964417 -0.2332596778869629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.14121699333190918</internalNodes>
          <leafValues>0.3818224370479584 -0.18903565406799316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.03319299966096878</internalNodes>
          <leafValues>0.39099618792533875 -0.1867406666278839</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.009897383861243725</internalNodes>
          <leafValues>-0.11758164316415787 0.5406412482261658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.013009035028517246</internalNodes>
          <leafValues>0.5688958168029785 -0.10714701563119888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0006077620200812817</internalNodes>
          <leafValues>-0.4140012860298157 0.16541770100593567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.004392471630126238</internalNodes>
          <leafValues>0.10051597654819489 -0.6174387335777283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.004800034686923027</internalNodes>
          <leafValues>-0.6570876240730286 0.08277430385351181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.019294776022434235</internalNodes>
          <leafValues>0.37804946303367615 -0.18053659796714783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0033007152378559113</internalNodes>
          <leafValues>0.29195457696914673 -0.1968926638364792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.005534047726541758</internalNodes>
          <leafValues>-0.17348620295524597 0.3478793203830719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.00291105592623353</internalNodes>
          <leafValues>0.12346622347831726 -0.5236622095108032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.03266634792089462</internalNodes>
          <leafValues>0.5854361653327942 -0.11156858503818512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.007890076376497746</internalNodes>
          <leafValues>-0.13675431907176971 0.43546780943870544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.0011966251768171787</internalNodes>
          <leafValues>-0.7009727358818054 0.08758718520402908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0019757351838052273</internalNodes>
          <leafValues>-0.2077360451221466 0.24874277412891388</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.3883458375930786</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 190 -0.0005316200549714267</internalNodes>
          <leafValues>0.3519187271595001 -0.21067224442958832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.1394197642803192</internalNodes>
          <leafValues>0.4425384998321533 -0.1532311886548996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.003218584693968296</internalNodes>
          <leafValues>-0.667170524597168 0.11463840305805206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.00321464566513896</internalNodes>
          <leafValues>-0.23034411668777466 0.3533015549182892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.004860781133174896</internalNodes>
          <leafValues>0.11064129322767258 -0.6664733290672302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.0022196294739842415</internalNodes>
          <leafValues>-0.19080835580825806 0.3739205598831177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0014996891841292381</internalNodes>
          <leafValues>-0.14411672949790955 0.4931041896343231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.01800159178674221</internalNodes>
          <leafValues>-0.598031759262085 0.12204012274742126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.0018071250524371862</internalNodes>
          <leafValues>0.25593599677085876 -0.2906496226787567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.002653529867529869</internalNodes>
          <leafValues>0.12826327979564667 -0.5006421208381653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.002274084836244583</internalNodes>
          <leafValues>-0.18902666866779327 0.30130434036254883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.0011676547583192587</internalNodes>
          <leafValues>0.399482786655426 -0.1518852859735489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.01432124339044094</internalNodes>
          <leafValues>-0.12407179176807404 0.6065469980239868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.0006708477158099413</internalNodes>
          <leafValues>0.11535841971635818 -0.5425084829330444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.013378489762544632</internalNodes>
          <leafValues>0.6812548637390137 -0.08829668164253235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.120047926902771</internalNodes>
          <leafValues>0.0807112380862236 -0.791283369064331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.007089394610375166</internalNodes>
          <leafValues>0.2059859186410904 -0.2759909927845001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.004470203537493944</internalNodes>
          <leafValues>-0.2955811619758606 0.162270650267601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 0.02893161214888096</internalNodes>
          <leafValues>-0.10874804854393005 0.4999150037765503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -5.3824907809030265e-05</internalNodes>
          <leafValues>0.2563498616218567 -0.22293613851070404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.00041608698666095734</internalNodes>
          <leafValues>-0.14107640087604523 0.41589128971099854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.22528129816055298</internalNodes>
          <leafValues>-0.09107327461242676 0.5634227991104126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.008048304356634617</internalNodes>
          <leafValues>-0.1316680908203125 0.4254179000854492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.004583707544952631</internalNodes>
          <leafValues>0.08636604249477386 -0.7335384488105774</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.1752163171768188</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 95 0.0010266073513776064</internalNodes>
          <leafValues>-0.2347264289855957 0.3283389210700989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.0035483301617205143</internalNodes>
          <leafValues>-0.5451937913894653 0.12834687530994415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.0013885388616472483</internalNodes>
          <leafValues>0.398809015750885 -0.18940946459770203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.0028570108115673065</internalNodes>
          <leafValues>0.38965165615081787 -0.17399919033050537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.02322922646999359</internalNodes>
          <leafValues>0.30458295345306396 -0.21369215846061707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.019331853836774826</internalNodes>
          <leafValues>0.09493706375360489 -0.6566898822784424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.002045311965048313</internalNodes>
          <leafValues>-0.44934511184692383 0.13802899420261383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.1299394965171814</internalNodes>
          <leafValues>0.3692137598991394 -0.18480394780635834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0014996891841292381</internalNodes>
          <leafValues>-0.13171708583831787 0.4501051902770996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.023463215678930283</internalNodes>
          <leafValues>0.15347135066986084 -0.4193696975708008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.00206781760789454</internalNodes>
          <leafValues>-0.1921156346797943 0.34483781456947327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0002700418990571052</internalNodes>
          <leafValues>0.1855948567390442 -0.34196141362190247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.00245095556601882</internalNodes>
          <leafValues>0.5014739036560059 -0.13693752884864807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.0334448404610157</internalNodes>
          <leafValues>-0.23999527096748352 0.24009044468402863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.002401843201369047</internalNodes>
          <leafValues>0.5181700587272644 -0.11372602730989456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.0027806791476905346</internalNodes>
          <leafValues>-0.1038113608956337 0.5555793046951294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.18559083342552185</internalNodes>
          <leafValues>0.5654268860816956 -0.0965203195810318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.003834566567093134</internalNodes>
          <leafValues>0.3264845609664917 -0.16923213005065918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.010030271485447884</internalNodes>
          <leafValues>-0.1382724642753601 0.4714808464050293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.002039139624685049</internalNodes>
          <leafValues>-0.2581857740879059 0.2175496220588684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.003936320543289185</internalNodes>
          <leafValues>-0.44760480523109436 0.12298557162284851</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.2952371835708618</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 190 -0.0004935768665745854</internalNodes>
          <leafValues>0.3398549556732178 -0.20803877711296082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.005147336050868034</internalNodes>
          <leafValues>-0.19144980609416962 0.3871907889842987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.013651102781295776</internalNodes>
          <leafValues>0.15179523825645447 -0.4804542660713196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 0.023665234446525574</internalNodes>
          <leafValues>-0.17820924520492554 0.4594278037548065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.004111722111701965</internalNodes>
          <leafValues>0.13245108723640442 -0.5927366614341736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.013805335387587547</internalNodes>
          <leafValues>-0.3428012430667877 0.20501397550106049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.0005209925584495068</internalNodes>
          <leafValues>-0.4789164960384369 0.14838431775569916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.05175226554274559</internalNodes>
          <leafValues>0.5099233984947205 -0.12949274480342865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.007833687588572502</internalNodes>
          <leafValues>-0.16644352674484253 0.5318127274513245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.001598498784005642</internalNodes>
          <leafValues>0.1208876445889473 -0.5553329586982727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.00743594067171216</internalNodes>
          <leafValues>-0.1343536376953125 0.5225915312767029</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.024997802451252937</internalNodes>
          <leafValues>-0.6955022811889648 0.09593891352415085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.13598856329917908</internalNodes>
          <leafValues>-0.35212767124176025 0.1846805214881897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.2297917902469635</internalNodes>
          <leafValues>0.5342976450920105 -0.1387878954410553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.3001115322113037</internalNodes>
          <leafValues>-0.8404396772384644 0.0899808257818222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.005898520816117525</internalNodes>
          <leafValues>-0.1859404742717743 0.3481675982475281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0002893961500376463</internalNodes>
          <leafValues>-0.13421952724456787 0.40155676007270813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 0.010937897488474846</internalNodes>
          <leafValues>-0.10121135413646698 0.5968628525733948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.09525133669376373</internalNodes>
          <leafValues>0.2811429500579834 -0.22308668494224548</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.258076786994934</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 106 0.0007891542045399547</internalNodes>
          <leafValues>-0.23091056942939758 0.35071074962615967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.0006436241092160344</internalNodes>
          <leafValues>-0.5352333188056946 0.1404188722372055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.008656350895762444</internalNodes>
          <leafValues>-0.2263331264257431 0.2997431457042694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.015991076827049255</internalNodes>
          <leafValues>0.12063932418823242 -0.601652204990387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.004598045721650124</internalNodes>
          <leafValues>-0.22277681529521942 0.3336709141731262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.01043837983161211</internalNodes>
          <leafValues>-0.1257219910621643 0.5488949418067932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.00871748011559248</internalNodes>
          <leafValues>0.5859963297843933 -0.10461548715829849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.050496719777584076</internalNodes>
          <leafValues>0.32976049184799194 -0.21480363607406616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.011411815881729126</internalNodes>
          <leafValues>-0.13821855187416077 0.4854447841644287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.14788523316383362</internalNodes>
          <leafValues>0.4833983778953552 -0.13869144022464752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.004184681922197342</internalNodes>
          <leafValues>-0.19900351762771606 0.4039914011955261</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.005193466320633888</internalNodes>
          <leafValues>0.1359994262456894 -0.5467898845672607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.003620840609073639</internalNodes>
          <leafValues>0.630670428276062 -0.11768540740013123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.005172098986804485</internalNodes>
          <leafValues>0.31974276900291443 -0.1964074820280075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.002211474347859621</internalNodes>
          <leafValues>0.35901811718940735 -0.16984356939792633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.13745984435081482</internalNodes>
          <leafValues>0.44172951579093933 -0.14413422346115112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.004821241367608309</internalNodes>
          <leafValues>-0.06797584891319275 0.84421706199646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0007196298101916909</internalNodes>
          <leafValues>-0.7388097643852234 0.09790824353694916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.0036857789382338524</internalNodes>
          <leafValues>0.2570885121822357 -0.24527013301849365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.00785912200808525</internalNodes>
          <leafValues>0.49033933877944946 -0.14277049899101257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.011560216546058655</internalNodes>
          <leafValues>0.18486036360263824 -0.3280377984046936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0003673543396871537</internalNodes>
          <leafValues>0.2869347631931305 -0.25991877913475037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 0.06465607136487961</internalNodes>
          <leafValues>-0.1975412666797638 0.3649616539478302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.1317501962184906</internalNodes>
          <leafValues>0.6236424446105957 -0.12218663841485977</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.315271258354187</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 101 0.0010803758632391691</internalNodes>
          <leafValues>-0.19800147414207458 0.45482540130615234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.001573009300045669</internalNodes>
          <leafValues>-0.6448311805725098 0.15036992728710175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.002060728147625923</internalNodes>
          <leafValues>-0.21942485868930817 0.45938441157341003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.00904965028166771</internalNodes>
          <leafValues>-0.4904080331325531 0.17831380665302277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.00032250717049464583</internalNodes>
          <leafValues>0.1686253696680069 -0.4930826723575592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.0036893137730658054</internalNodes>
          <leafValues>0.3664287030696869 -0.24349439144134521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.0004281117580831051</internalNodes>
          <leafValues>-0.26662972569465637 0.30986538529396057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.019509607926011086</internalNodes>
          <leafValues>-0.27839356660842896 0.33257925510406494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0017865619156509638</internalNodes>
          <leafValues>0.8094114065170288 -0.1069483682513237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.0012079218868166208</internalNodes>
          <leafValues>0.37992680072784424 -0.17996501922607422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.0040056961588561535</internalNodes>
          <leafValues>0.5534476637840271 -0.13271038234233856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.0013925929088145494</internalNodes>
          <leafValues>-0.21837936341762543 0.33747977018356323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.013012811541557312</internalNodes>
          <leafValues>-0.1520649641752243 0.5861364603042603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.07090586423873901</internalNodes>
          <leafValues>0.5697344541549683 -0.13115370273590088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.0031435545533895493</internalNodes>
          <leafValues>0.493584543466568 -0.1450578272342682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.00017826847033575177</internalNodes>
          <leafValues>-0.1819712519645691 0.4333149790763855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.10590573400259018</internalNodes>
          <leafValues>0.12142521888017654 -0.6456413269042969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.0003434753743931651</internalNodes>
          <leafValues>0.18715590238571167 -0.42853567004203796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0002746793907135725</internalNodes>
          <leafValues>-0.17141364514827728 0.4684968590736389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.0025493078865110874</internalNodes>
          <leafValues>0.15775150060653687 -0.519382119178772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0015287919668480754</internalNodes>
          <leafValues>0.3991064131259918 -0.2044575959444046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.003142949193716049</internalNodes>
          <leafValues>-0.3148604929447174 0.24949288368225098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.0006172202411107719</internalNodes>
          <leafValues>-0.15990790724754333 0.5884111523628235</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.1952675580978394</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 101 0.0010803758632391691</internalNodes>
          <leafValues>-0.21442031860351562 0.5406774878501892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.004087134264409542</internalNodes>
          <leafValues>0.2861291170120239 -0.39083221554756165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.000402720645070076</internalNodes>
          <leafValues>0.35363689064979553 -0.3614121079444885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.00610923208296299</internalNodes>
          <leafValues>0.7924882173538208 -0.14995317161083221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.07437826693058014</internalNodes>
          <leafValues>0.18419651687145233 -0.6794759035110474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.0012307476717978716</internalNodes>
          <leafValues>0.13689345121383667 -0.7244575619697571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.00131878477986902</internalNodes>
          <leafValues>-0.41815829277038574 0.2426263988018036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.020073648542165756</internalNodes>
          <leafValues>0.6252885460853577 -0.160557359457016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.0046818796545267105</internalNodes>
          <leafValues>-0.2454863041639328 0.42846694588661194</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0011762595968320966</internalNodes>
          <leafValues>0.34657663106918335 -0.36082881689071655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.005996176972985268</internalNodes>
          <leafValues>-0.12386256456375122 0.8432846665382385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0073102302849292755</internalNodes>
          <leafValues>-0.15033471584320068 0.6643261909484863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.0146121084690094</internalNodes>
          <leafValues>0.6517179608345032 -0.18636706471443176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.018934907391667366</internalNodes>
          <leafValues>-0.2788083255290985 0.3735283315181732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0005764391389675438</internalNodes>
          <leafValues>-0.6224444508552551 0.2017340362071991</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.4683436155319214</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 0.00012403416621964425</internalNodes>
          <leafValues>-0.25451377034187317 0.6259996891021729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.005300858058035374</internalNodes>
          <leafValues>0.489704966545105 -0.3582477271556854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.014495774172246456</internalNodes>
          <leafValues>0.8287336826324463 -0.2023560255765915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.0035226342733949423</internalNodes>
          <leafValues>-0.17773494124412537 0.7358421087265015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.000919247861020267</internalNodes>
          <leafValues>-0.12216269224882126 0.9999893307685852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.11053163558244705</internalNodes>
          <leafValues>0.9143454432487488 -0.11648653447628021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.1697259396314621</internalNodes>
          <leafValues>-0.37045422196388245 0.4560038149356842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.009481975808739662</internalNodes>
          <leafValues>-0.22238734364509583 0.7552205920219421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.0008422883693128824</internalNodes>
          <leafValues>-0.2983182966709137 0.5335326194763184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.027650408446788788</internalNodes>
          <leafValues>-0.17840425670146942 0.7702004313468933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.003551361383870244</internalNodes>
          <leafValues>-0.19836753606796265 0.66513991355896</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>12 6 2 1 -1.0</_>
        <_>13 6 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 6 2 1 -1.0</_>
        <_>23 6 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>38 14 2 1 -1.0</_>
        <_>39 14 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 0 2 3 -1.0</_>
        <_>29 0 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 3 -1.0</_>
        <_>19 10 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 2 3 -1.0</_>
        <_>31 10 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 2 3 -1.0</_>
        <_>3 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 2 3 -1.0</_>
        <_>15 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 2 3 -1.0</_>
        <_>17 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 12 2 3 -1.0</_>
        <_>31 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 2 5 -1.0</_>
        <_>17 10 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>36 2 2 11 -1.0</_>
        <_>37 2 1 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 6 1 -1.0</_>
        <_>13 10 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 6 1 -1.0</_>
        <_>23 10 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 6 1 -1.0</_>
        <_>11 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 12 6 1 -1.0</_>
        <_>23 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>32 12 6 1 -1.0</_>
        <_>35 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 6 1 -1.0</_>
        <_>7 14 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 6 3 -1.0</_>
        <_>21 8 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 6 3 -1.0</_>
        <_>5 10 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 6 3 -1.0</_>
        <_>13 10 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 10 6 3 -1.0</_>
        <_>37 10 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 12 6 3 -1.0</_>
        <_>23 12 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 6 5 -1.0</_>
        <_>21 8 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 6 5 -1.0</_>
        <_>17 10 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 6 5 -1.0</_>
        <_>21 10 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 6 7 -1.0</_>
        <_>3 8 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 6 7 -1.0</_>
        <_>15 8 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 10 1 -1.0</_>
        <_>27 10 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 10 3 -1.0</_>
        <_>21 10 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 10 3 -1.0</_>
        <_>35 10 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 10 3 -1.0</_>
        <_>5 12 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 8 14 1 -1.0</_>
        <_>33 8 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 14 1 -1.0</_>
        <_>27 10 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 4 14 3 -1.0</_>
        <_>29 4 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 14 3 -1.0</_>
        <_>7 10 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 10 14 3 -1.0</_>
        <_>33 10 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 14 3 -1.0</_>
        <_>11 12 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 14 5 -1.0</_>
        <_>11 4 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 18 1 -1.0</_>
        <_>15 10 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 26 3 -1.0</_>
        <_>23 12 13 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 30 5 -1.0</_>
        <_>19 10 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 34 1 -1.0</_>
        <_>21 10 17 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 34 5 -1.0</_>
        <_>23 10 17 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 6 1 2 -1.0</_>
        <_>24 7 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 1 2 -1.0</_>
        <_>8 13 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 1 2 -1.0</_>
        <_>8 15 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 1 6 -1.0</_>
        <_>18 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 1 10 -1.0</_>
        <_>0 9 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 1 10 -1.0</_>
        <_>10 9 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 4 1 10 -1.0</_>
        <_>28 9 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 6 -1.0</_>
        <_>8 9 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 6 -1.0</_>
        <_>8 13 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>36 6 3 10 -1.0</_>
        <_>36 11 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 3 14 -1.0</_>
        <_>0 7 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 5 2 -1.0</_>
        <_>8 13 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 5 2 -1.0</_>
        <_>16 13 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 14 5 2 -1.0</_>
        <_>28 15 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 7 2 -1.0</_>
        <_>8 15 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 4 7 6 -1.0</_>
        <_>28 7 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 7 6 -1.0</_>
        <_>6 9 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 12 9 2 -1.0</_>
        <_>20 13 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 9 2 -1.0</_>
        <_>14 15 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 14 9 2 -1.0</_>
        <_>26 15 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 4 11 10 -1.0</_>
        <_>22 9 11 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 13 2 -1.0</_>
        <_>12 5 13 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 13 6 -1.0</_>
        <_>12 13 13 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 13 10 -1.0</_>
        <_>14 7 13 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 13 10 -1.0</_>
        <_>18 7 13 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 15 2 -1.0</_>
        <_>10 13 15 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 2 15 10 -1.0</_>
        <_>22 7 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 15 14 -1.0</_>
        <_>12 7 15 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 14 17 2 -1.0</_>
        <_>20 15 17 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 17 6 -1.0</_>
        <_>22 13 17 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 17 10 -1.0</_>
        <_>14 7 17 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 19 6 -1.0</_>
        <_>6 3 19 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 19 10 -1.0</_>
        <_>8 9 19 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 21 6 -1.0</_>
        <_>16 3 21 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 23 6 -1.0</_>
        <_>4 11 23 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 23 6 -1.0</_>
        <_>10 11 23 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 25 2 -1.0</_>
        <_>2 13 25 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 25 6 -1.0</_>
        <_>4 11 25 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 25 6 -1.0</_>
        <_>12 11 25 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 27 2 -1.0</_>
        <_>10 15 27 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 27 6 -1.0</_>
        <_>0 3 27 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 27 6 -1.0</_>
        <_>2 11 27 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 29 6 -1.0</_>
        <_>8 7 29 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 29 10 -1.0</_>
        <_>6 5 29 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 31 2 -1.0</_>
        <_>4 9 31 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 33 2 -1.0</_>
        <_>0 15 33 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 33 2 -1.0</_>
        <_>2 15 33 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 33 6 -1.0</_>
        <_>2 11 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 33 6 -1.0</_>
        <_>2 13 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 33 10 -1.0</_>
        <_>6 7 33 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 3 1 -1.0</_>
        <_>15 6 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 1 -1.0</_>
        <_>9 12 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 12 3 1 -1.0</_>
        <_>31 12 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 3 3 -1.0</_>
        <_>3 8 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 3 -1.0</_>
        <_>7 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 3 3 -1.0</_>
        <_>21 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 10 3 3 -1.0</_>
        <_>29 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 3 5 -1.0</_>
        <_>13 8 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 3 5 -1.0</_>
        <_>13 10 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 3 5 -1.0</_>
        <_>23 10 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 3 9 -1.0</_>
        <_>17 0 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 3 9 -1.0</_>
        <_>3 4 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 3 9 -1.0</_>
        <_>13 6 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 3 13 -1.0</_>
        <_>13 0 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 9 1 -1.0</_>
        <_>3 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 9 1 -1.0</_>
        <_>9 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 9 1 -1.0</_>
        <_>15 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 1 -1.0</_>
        <_>19 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 10 9 1 -1.0</_>
        <_>29 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 9 1 -1.0</_>
        <_>5 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 9 1 -1.0</_>
        <_>7 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 9 1 -1.0</_>
        <_>9 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 12 9 1 -1.0</_>
        <_>25 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 10 9 3 -1.0</_>
        <_>29 10 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 12 9 3 -1.0</_>
        <_>27 12 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 8 9 5 -1.0</_>
        <_>27 8 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 9 5 -1.0</_>
        <_>17 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 5 -1.0</_>
        <_>19 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 9 5 -1.0</_>
        <_>21 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 10 9 5 -1.0</_>
        <_>31 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 6 9 9 -1.0</_>
        <_>33 6 3 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 15 1 -1.0</_>
        <_>17 6 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 15 1 -1.0</_>
        <_>5 8 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 12 15 1 -1.0</_>
        <_>23 12 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 14 15 1 -1.0</_>
        <_>21 14 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 6 15 3 -1.0</_>
        <_>27 6 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 21 1 -1.0</_>
        <_>9 10 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 21 3 -1.0</_>
        <_>7 12 7 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 21 7 -1.0</_>
        <_>25 8 7 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 27 9 -1.0</_>
        <_>15 6 9 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 33 1 -1.0</_>
        <_>17 12 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 33 3 -1.0</_>
        <_>17 2 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 1 3 -1.0</_>
        <_>18 1 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 1 3 -1.0</_>
        <_>18 3 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 8 1 3 -1.0</_>
        <_>30 9 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 1 3 -1.0</_>
        <_>30 11 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 3 3 -1.0</_>
        <_>6 7 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 6 3 3 -1.0</_>
        <_>28 7 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 3 -1.0</_>
        <_>6 9 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 3 -1.0</_>
        <_>8 11 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 12 3 3 -1.0</_>
        <_>24 13 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 3 9 -1.0</_>
        <_>6 3 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 9 -1.0</_>
        <_>6 7 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 6 3 9 -1.0</_>
        <_>28 9 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 5 3 -1.0</_>
        <_>18 3 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 12 5 3 -1.0</_>
        <_>18 13 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 5 9 -1.0</_>
        <_>6 7 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 5 9 -1.0</_>
        <_>16 9 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 7 3 -1.0</_>
        <_>12 7 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 6 7 3 -1.0</_>
        <_>28 7 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 7 3 -1.0</_>
        <_>0 13 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 7 9 -1.0</_>
        <_>6 7 7 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 9 3 -1.0</_>
        <_>18 3 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 3 -1.0</_>
        <_>16 11 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 9 9 -1.0</_>
        <_>4 7 9 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 4 9 9 -1.0</_>
        <_>28 7 9 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 11 3 -1.0</_>
        <_>12 13 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 4 11 9 -1.0</_>
        <_>24 7 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 11 15 -1.0</_>
        <_>4 5 11 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 13 3 -1.0</_>
        <_>16 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 13 3 -1.0</_>
        <_>12 11 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 15 3 -1.0</_>
        <_>12 3 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 15 3 -1.0</_>
        <_>16 3 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 15 3 -1.0</_>
        <_>12 5 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 15 3 -1.0</_>
        <_>8 7 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 17 3 -1.0</_>
        <_>2 13 17 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 19 3 -1.0</_>
        <_>12 13 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 19 3 -1.0</_>
        <_>14 13 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 12 19 3 -1.0</_>
        <_>20 13 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 19 9 -1.0</_>
        <_>18 9 19 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 21 3 -1.0</_>
        <_>4 7 21 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 21 15 -1.0</_>
        <_>12 5 21 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 23 3 -1.0</_>
        <_>4 13 23 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 23 3 -1.0</_>
        <_>16 13 23 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 23 9 -1.0</_>
        <_>2 9 23 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 27 3 -1.0</_>
        <_>6 13 27 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 29 3 -1.0</_>
        <_>0 7 29 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 29 3 -1.0</_>
        <_>4 7 29 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 29 3 -1.0</_>
        <_>8 7 29 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 29 3 -1.0</_>
        <_>6 9 29 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 31 15 -1.0</_>
        <_>6 5 31 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 33 3 -1.0</_>
        <_>2 7 33 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 33 3 -1.0</_>
        <_>2 13 33 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 2 2 2 -1.0</_>
        <_>21 2 1 1 2.0</_>
        <_>20 3 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 4 2 2 -1.0</_>
        <_>19 4 1 1 2.0</_>
        <_>18 5 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 4 2 2 -1.0</_>
        <_>27 4 1 1 2.0</_>
        <_>26 5 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 2 6 -1.0</_>
        <_>13 8 1 3 2.0</_>
        <_>12 11 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 2 6 -1.0</_>
        <_>17 8 1 3 2.0</_>
        <_>16 11 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 2 6 -1.0</_>
        <_>17 10 1 3 2.0</_>
        <_>16 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 2 6 -1.0</_>
        <_>23 10 1 3 2.0</_>
        <_>22 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 2 10 -1.0</_>
        <_>3 2 1 5 2.0</_>
        <_>2 7 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 2 10 -1.0</_>
        <_>9 6 1 5 2.0</_>
        <_>8 11 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 4 6 2 -1.0</_>
        <_>23 4 3 1 2.0</_>
        <_>20 5 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 6 2 -1.0</_>
        <_>3 6 3 1 2.0</_>
        <_>0 7 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 8 6 2 -1.0</_>
        <_>37 8 3 1 2.0</_>
        <_>34 9 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 6 2 -1.0</_>
        <_>9 10 3 1 2.0</_>
        <_>6 11 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 6 2 -1.0</_>
        <_>23 10 3 1 2.0</_>
        <_>20 11 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 10 6 2 -1.0</_>
        <_>31 10 3 1 2.0</_>
        <_>28 11 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 6 2 -1.0</_>
        <_>33 10 3 1 2.0</_>
        <_>30 11 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 6 -1.0</_>
        <_>17 0 3 3 2.0</_>
        <_>14 3 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 6 6 -1.0</_>
        <_>5 6 3 3 2.0</_>
        <_>2 9 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 6 6 -1.0</_>
        <_>19 8 3 3 2.0</_>
        <_>16 11 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 8 6 6 -1.0</_>
        <_>31 8 3 3 2.0</_>
        <_>28 11 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 6 6 10 -1.0</_>
        <_>37 6 3 5 2.0</_>
        <_>34 11 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 14 -1.0</_>
        <_>3 2 3 7 2.0</_>
        <_>0 9 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 10 2 -1.0</_>
        <_>5 8 5 1 2.0</_>
        <_>0 9 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 10 2 -1.0</_>
        <_>13 10 5 1 2.0</_>
        <_>8 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 10 2 -1.0</_>
        <_>27 10 5 1 2.0</_>
        <_>22 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 10 2 -1.0</_>
        <_>7 12 5 1 2.0</_>
        <_>2 13 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 10 6 -1.0</_>
        <_>23 2 5 3 2.0</_>
        <_>18 5 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 6 10 6 -1.0</_>
        <_>35 6 5 3 2.0</_>
        <_>30 9 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 10 6 -1.0</_>
        <_>5 8 5 3 2.0</_>
        <_>0 11 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 10 10 -1.0</_>
        <_>17 6 5 5 2.0</_>
        <_>12 11 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 14 14 2 -1.0</_>
        <_>33 14 7 1 2.0</_>
        <_>26 15 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 2 14 6 -1.0</_>
        <_>27 2 7 3 2.0</_>
        <_>20 5 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 14 6 -1.0</_>
        <_>15 6 7 3 2.0</_>
        <_>8 9 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 14 6 -1.0</_>
        <_>15 8 7 3 2.0</_>
        <_>8 11 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 14 14 -1.0</_>
        <_>7 0 7 7 2.0</_>
        <_>0 7 7 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 0 14 14 -1.0</_>
        <_>33 0 7 7 2.0</_>
        <_>26 7 7 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 30 6 -1.0</_>
        <_>19 10 15 3 2.0</_>
        <_>4 13 15 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 34 6 -1.0</_>
        <_>19 8 17 3 2.0</_>
        <_>2 11 17 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 34 10 -1.0</_>
        <_>23 6 17 5 2.0</_>
        <_>6 11 17 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 34 14 -1.0</_>
        <_>23 2 17 7 2.0</_>
        <_>6 9 17 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
