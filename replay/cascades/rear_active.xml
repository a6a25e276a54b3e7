<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9970883902299847</minHitRate>
    <maxFalseAlarm>0.49292809473655774</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>50</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode>
  </featureParams>
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.229856252670288</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 215 -0.005503815598785877</internalNodes>
          <leafValues>0.36687907576560974 -0.2556578516960144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.003141417633742094</internalNodes>
          <leafValues>0.44201964139938354 -0.19208790361881256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.18074370920658112</internalNodes>
          <leafValues>0.100748211145401 -0.8855065703392029</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.004282326437532902</internalNodes>
          <leafValues>-0.18996308743953705 0.41158220171928406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.010093760676681995</internalNodes>
          <leafValues>-0.14666306972503662 0.39286890625953674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.0003495444543659687</internalNodes>
          <leafValues>0.2499367743730545 -0.1899736076593399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.0015626189997419715</internalNodes>
          <leafValues>0.3029814660549164 -0.15313780307769775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 0.022406432777643204</internalNodes>
          <leafValues>-0.09148760885000229 0.5136309862136841</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.015371873043477535</internalNodes>
          <leafValues>0.41867879033088684 -0.1207980290055275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0017132700886577368</internalNodes>
          <leafValues>0.2862924337387085 -0.16756261885166168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.002644169144332409</internalNodes>
          <leafValues>0.3640987277030945 -0.11429135501384735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.02608899585902691</internalNodes>
          <leafValues>0.39891916513442993 -0.10167244076728821</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.004154427908360958</internalNodes>
          <leafValues>0.12481918931007385 -0.3389819860458374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 0.1504875272512436</internalNodes>
          <leafValues>-0.07392822951078415 0.5728671550750732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.06820668280124664</internalNodes>
          <leafValues>0.3266850709915161 -0.12232011556625366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0031559737399220467</internalNodes>
          <leafValues>0.30789539217948914 -0.14040498435497284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 -0.030087273567914963</internalNodes>
          <leafValues>0.29399576783180237 -0.13456712663173676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.01659964583814144</internalNodes>
          <leafValues>0.3115392327308655 -0.1629973202943802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.011120934039354324</internalNodes>
          <leafValues>0.3300599157810211 -0.12407941371202469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.000596800004132092</internalNodes>
          <leafValues>0.2821580767631531 -0.13708679378032684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0037056519649922848</internalNodes>
          <leafValues>-0.15207140147686005 0.26645785570144653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0029659620486199856</internalNodes>
          <leafValues>0.13097883760929108 -0.30292725563049316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.007269435096532106</internalNodes>
          <leafValues>-0.08064210414886475 0.48113933205604553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.0017421452794224024</internalNodes>
          <leafValues>0.2871531844139099 -0.12198904156684875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.00751061737537384</internalNodes>
          <leafValues>-0.11127924174070358 0.3093816637992859</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.005948222242295742</internalNodes>
          <leafValues>-0.12151229381561279 0.29160672426223755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.001455262303352356</internalNodes>
          <leafValues>0.10219621658325195 -0.3514043986797333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.04044371843338013</internalNodes>
          <leafValues>0.4669794738292694 -0.079011932015419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.003964428789913654</internalNodes>
          <leafValues>-0.11360277980566025 0.318971186876297</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.2415246963500977</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 39 0.012190699577331543</internalNodes>
          <leafValues>-0.1563718616962433 0.3491275906562805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.0012487304629758</internalNodes>
          <leafValues>0.31732064485549927 -0.16633403301239014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.004293669015169144</internalNodes>
          <leafValues>0.367221474647522 -0.14652380347251892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.0008826701086945832</internalNodes>
          <leafValues>0.08860145509243011 -0.5520268678665161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.002848658710718155</internalNodes>
          <leafValues>0.3047712445259094 -0.13391607999801636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.016322283074259758</internalNodes>
          <leafValues>-0.10474997013807297 0.38982346653938293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 -0.012485221028327942</internalNodes>
          <leafValues>0.3531345725059509 -0.15232954919338226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.00928102433681488</internalNodes>
          <leafValues>0.4316861927509308 -0.08508069813251495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.006392679177224636</internalNodes>
          <leafValues>0.3089309334754944 -0.11449842900037766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0008720469195395708</internalNodes>
          <leafValues>0.07227671146392822 -0.5134897232055664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.002369360765442252</internalNodes>
          <leafValues>-0.133827805519104 0.26973557472229004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.003997399006038904</internalNodes>
          <leafValues>-0.15347059071063995 0.21598149836063385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.012743337079882622</internalNodes>
          <leafValues>0.26007428765296936 -0.12596124410629272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.0045385174453258514</internalNodes>
          <leafValues>-0.1161051094532013 0.2869446277618408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.04899637773633003</internalNodes>
          <leafValues>-0.05448433384299278 0.5644752383232117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.0016616031061857939</internalNodes>
          <leafValues>0.22067104279994965 -0.15377339720726013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.001697584055364132</internalNodes>
          <leafValues>0.2104143649339676 -0.1461058259010315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 0.006896423175930977</internalNodes>
          <leafValues>-0.11739474534988403 0.2650991380214691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0008613320533186197</internalNodes>
          <leafValues>-0.5048356652259827 0.06543967127799988</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.00114404724445194</internalNodes>
          <leafValues>0.23271721601486206 -0.13243445754051208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.0009812251664698124</internalNodes>
          <leafValues>0.20784616470336914 -0.13411103188991547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.0010600320529192686</internalNodes>
          <leafValues>-0.11172838509082794 0.2518666982650757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0013660937547683716</internalNodes>
          <leafValues>-0.5354220867156982 0.05471000820398331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.0045866589061915874</internalNodes>
          <leafValues>-0.059585828334093094 0.48550498485565186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.03511431813240051</internalNodes>
          <leafValues>0.03785029798746109 -0.7775619626045227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.010781830176711082</internalNodes>
          <leafValues>0.24742768704891205 -0.1138232871890068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -2.042828236881178e-05</internalNodes>
          <leafValues>0.20012708008289337 -0.13156606256961823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.03737007454037666</internalNodes>
          <leafValues>0.3921235203742981 -0.06510694324970245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 0.0018755726050585508</internalNodes>
          <leafValues>-0.1335941106081009 0.22957472503185272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 0.035877689719200134</internalNodes>
          <leafValues>-0.05257416516542435 0.5028172731399536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.003129179123789072</internalNodes>
          <leafValues>-0.11492003500461578 0.2273911088705063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.0063150180503726006</internalNodes>
          <leafValues>0.21706297993659973 -0.11842072010040283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.08963902294635773</internalNodes>
          <leafValues>-0.7052466869354248 0.041502177715301514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.00214272434823215</internalNodes>
          <leafValues>0.1412794440984726 -0.17066895961761475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.033673956990242004</internalNodes>
          <leafValues>-0.7015695571899414 0.03722938895225525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.0023081758990883827</internalNodes>
          <leafValues>-0.14628423750400543 0.17456845939159393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.03645430505275726</internalNodes>
          <leafValues>-0.5188980102539062 0.04973229020833969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 0.006030883174389601</internalNodes>
          <leafValues>-0.06697399169206619 0.37635576725006104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.008843466639518738</internalNodes>
          <leafValues>-0.08342906087636948 0.2659876346588135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.004253582563251257</internalNodes>
          <leafValues>0.2029900699853897 -0.11232773959636688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.008169883862137794</internalNodes>
          <leafValues>0.21888621151447296 -0.10734531283378601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.015386012382805347</internalNodes>
          <leafValues>0.30415794253349304 -0.08959582448005676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 0.0015091437380760908</internalNodes>
          <leafValues>-0.09451684355735779 0.2642109990119934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.008243482559919357</internalNodes>
          <leafValues>0.2196800410747528 -0.1134001836180687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.033982064574956894</internalNodes>
          <leafValues>-0.4584239423274994 0.0631527304649353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 0.018873654305934906</internalNodes>
          <leafValues>-0.0908786952495575 0.3253318667411804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.000886295922100544</internalNodes>
          <leafValues>0.07525361329317093 -0.3170000910758972</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1885442733764648</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 219 -0.008070608600974083</internalNodes>
          <leafValues>0.2669864296913147 -0.18707549571990967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.00911359116435051</internalNodes>
          <leafValues>0.10055606812238693 -0.4577130377292633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.010911215096712112</internalNodes>
          <leafValues>0.25305482745170593 -0.1729646623134613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.03196632117033005</internalNodes>
          <leafValues>0.35310325026512146 -0.09704525023698807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.0009928051149472594</internalNodes>
          <leafValues>-0.07834532856941223 0.41966405510902405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.004099666606634855</internalNodes>
          <leafValues>0.06135336309671402 -0.5431521534919739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.012590041384100914</internalNodes>
          <leafValues>-0.11732634902000427 0.26507195830345154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0015463796444237232</internalNodes>
          <leafValues>-0.11962119489908218 0.25817322731018066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.024011269211769104</internalNodes>
          <leafValues>0.07962283492088318 -0.3920275866985321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.0006109662353992462</internalNodes>
          <leafValues>-0.1370072066783905 0.2423679083585739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.01307845488190651</internalNodes>
          <leafValues>0.22845959663391113 -0.1401437371969223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.0016866938676685095</internalNodes>
          <leafValues>0.2678596079349518 -0.10541902482509613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.026269592344760895</internalNodes>
          <leafValues>-0.7128198146820068 0.04065178334712982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.0010271724313497543</internalNodes>
          <leafValues>-0.1989561915397644 0.13606245815753937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 -0.0972544252872467</internalNodes>
          <leafValues>-0.5454323887825012 0.04294295608997345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.02367725595831871</internalNodes>
          <leafValues>0.3717767298221588 -0.07595386356115341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.009773862548172474</internalNodes>
          <leafValues>-0.10960816591978073 0.2668176293373108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0007571923197247088</internalNodes>
          <leafValues>0.06415165960788727 -0.4071856439113617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.00445522740483284</internalNodes>
          <leafValues>0.26825201511383057 -0.09977500140666962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 2.1560419554589316e-05</internalNodes>
          <leafValues>-0.20054891705513 0.13965639472007751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 0.0015715777408331633</internalNodes>
          <leafValues>-0.1330241560935974 0.1842164695262909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.011336036026477814</internalNodes>
          <leafValues>0.20458969473838806 -0.12719610333442688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 -0.005554270464926958</internalNodes>
          <leafValues>0.2475605309009552 -0.1092250645160675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.12214769423007965</internalNodes>
          <leafValues>-0.7709057331085205 0.03401200845837593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 -0.005034172907471657</internalNodes>
          <leafValues>0.21758611500263214 -0.1260269731283188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.22437891364097595</internalNodes>
          <leafValues>-0.03523799404501915 0.6229612827301025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.02249252237379551</internalNodes>
          <leafValues>0.3352891206741333 -0.06653307378292084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.00850863941013813</internalNodes>
          <leafValues>-0.10459249466657639 0.254502534866333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.3900918960571289</internalNodes>
          <leafValues>-0.7469250559806824 0.03434789180755615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.0030496215913444757</internalNodes>
          <leafValues>0.1757015883922577 -0.13252177834510803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.006757308728992939</internalNodes>
          <leafValues>-0.09232044219970703 0.2590053081512451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.021230613812804222</internalNodes>
          <leafValues>-0.3909321129322052 0.06430616974830627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.000589400646276772</internalNodes>
          <leafValues>0.1663823276758194 -0.13968786597251892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.006639300845563412</internalNodes>
          <leafValues>0.18404345214366913 -0.1331728994846344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 -0.07282859832048416</internalNodes>
          <leafValues>-0.39147520065307617 0.06185148283839226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.0038194924127310514</internalNodes>
          <leafValues>0.2978648543357849 -0.07519342750310898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.004595267586410046</internalNodes>
          <leafValues>0.23441649973392487 -0.09183824807405472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.021384425461292267</internalNodes>
          <leafValues>0.04715470224618912 -0.5280445218086243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 0.07668016850948334</internalNodes>
          <leafValues>0.050859905779361725 -0.4222090244293213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0004629039904102683</internalNodes>
          <leafValues>-0.5389294624328613 0.03848036006093025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0004799279267899692</internalNodes>
          <leafValues>0.040382903069257736 -0.4840127229690552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.0014322944916784763</internalNodes>
          <leafValues>0.1179845780134201 -0.18596762418746948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 0.0014992514625191689</internalNodes>
          <leafValues>-0.09059511125087738 0.2605368494987488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -5.11693287990056e-05</internalNodes>
          <leafValues>0.15506134927272797 -0.13821768760681152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.03897295147180557</internalNodes>
          <leafValues>0.2436029016971588 -0.08850490301847458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.0033204921055585146</internalNodes>
          <leafValues>0.141377791762352 -0.15235193073749542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.10560797154903412</internalNodes>
          <leafValues>-0.7680249810218811 0.02741752564907074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.08680471777915955</internalNodes>
          <leafValues>-0.6280146837234497 0.02832232043147087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0010492339497432113</internalNodes>
          <leafValues>-0.4224753975868225 0.0448618084192276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.0023519438691437244</internalNodes>
          <leafValues>0.17147104442119598 -0.12108346819877625</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.0735458135604858</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 106 -0.006396508775651455</internalNodes>
          <leafValues>0.10395032167434692 -0.49801620841026306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.001548677682876587</internalNodes>
          <leafValues>-0.2256278097629547 0.16979683935642242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.002960955025628209</internalNodes>
          <leafValues>0.17182539403438568 -0.19352953135967255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 -0.006873915903270245</internalNodes>
          <leafValues>0.2780386209487915 -0.1299637109041214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.020649991929531097</internalNodes>
          <leafValues>0.31231313943862915 -0.10420525819063187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 0.013931508176028728</internalNodes>
          <leafValues>-0.09539657831192017 0.3146212100982666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.02173992432653904</internalNodes>
          <leafValues>0.32246115803718567 -0.09195267409086227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.0015669104177504778</internalNodes>
          <leafValues>0.08540783822536469 -0.3509339392185211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.0011914765927940607</internalNodes>
          <leafValues>0.25078538060188293 -0.12496500462293625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.015636876225471497</internalNodes>
          <leafValues>-0.040955621749162674 0.6774420738220215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.001663584727793932</internalNodes>
          <leafValues>-0.5568786263465881 0.05489512160420418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.0005925330333411694</internalNodes>
          <leafValues>0.22087229788303375 -0.11945357173681259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.0011493542697280645</internalNodes>
          <leafValues>-0.0816209614276886 0.3215616047382355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.026306189596652985</internalNodes>
          <leafValues>-0.04666890949010849 0.5013927817344666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.004999279044568539</internalNodes>
          <leafValues>0.06476155668497086 -0.44841253757476807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.0020328781101852655</internalNodes>
          <leafValues>-0.12468106299638748 0.21010905504226685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.006918903905898333</internalNodes>
          <leafValues>0.21181440353393555 -0.13197088241577148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.01026216335594654</internalNodes>
          <leafValues>0.21875470876693726 -0.12071183323860168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.005381269380450249</internalNodes>
          <leafValues>-0.12487196922302246 0.2098717987537384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.03637039661407471</internalNodes>
          <leafValues>0.051095589995384216 -0.5699741244316101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.0012688490096479654</internalNodes>
          <leafValues>-0.09303513169288635 0.27602022886276245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.00018040470604319125</internalNodes>
          <leafValues>0.07245900481939316 -0.3514179587364197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.22814376652240753</internalNodes>
          <leafValues>-0.050116702914237976 0.527847170829773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.002632932271808386</internalNodes>
          <leafValues>0.07224106788635254 -0.4353051483631134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.013951335102319717</internalNodes>
          <leafValues>0.2448059767484665 -0.102242611348629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 2.00428839889355e-05</internalNodes>
          <leafValues>-0.1839948445558548 0.13906168937683105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.005010198801755905</internalNodes>
          <leafValues>-0.09908714145421982 0.2885894179344177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.03349903225898743</internalNodes>
          <leafValues>0.3644077777862549 -0.06370413303375244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.006673428695648909</internalNodes>
          <leafValues>0.21935757994651794 -0.10620373487472534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.026749970391392708</internalNodes>
          <leafValues>0.05267177149653435 -0.45302289724349976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0015583743806928396</internalNodes>
          <leafValues>-0.08802793174982071 0.27323389053344727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 -0.08103124797344208</internalNodes>
          <leafValues>-0.6156894564628601 0.039218366146087646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.009930569678544998</internalNodes>
          <leafValues>-0.11456728726625443 0.22814716398715973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.08412285149097443</internalNodes>
          <leafValues>0.22342263162136078 -0.11342734843492508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.0044493828900158405</internalNodes>
          <leafValues>0.24265892803668976 -0.10025437921285629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 0.00877554900944233</internalNodes>
          <leafValues>-0.10146653652191162 0.24283364415168762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.08304325491189957</internalNodes>
          <leafValues>0.3256576359272003 -0.08372557908296585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.029947105795145035</internalNodes>
          <leafValues>-0.45225030183792114 0.05409696325659752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 0.05580025166273117</internalNodes>
          <leafValues>0.03128563612699509 -0.6858238577842712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.007287297863513231</internalNodes>
          <leafValues>0.20446406304836273 -0.1203603744506836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 -0.007274112664163113</internalNodes>
          <leafValues>0.27090874314308167 -0.0880558118224144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.007490586023777723</internalNodes>
          <leafValues>0.06345493346452713 -0.38867050409317017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.0028777492698282003</internalNodes>
          <leafValues>0.21669279038906097 -0.12268850207328796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 0.0027188765816390514</internalNodes>
          <leafValues>-0.11857599765062332 0.2059471160173416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 -0.0010697811376303434</internalNodes>
          <leafValues>0.23170822858810425 -0.10652375966310501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 0.100470632314682</internalNodes>
          <leafValues>0.04626918584108353 -0.4607583284378052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.0004497472837101668</internalNodes>
          <leafValues>0.03671182319521904 -0.4979284703731537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.0002854336053133011</internalNodes>
          <leafValues>-0.12024436146020889 0.17242716252803802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 -0.0012417605612426996</internalNodes>
          <leafValues>0.142115518450737 -0.1490701287984848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 -0.08182419836521149</internalNodes>
          <leafValues>-0.6739842891693115 0.029310530051589012</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1415938138961792</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 13 0.0020487550646066666</internalNodes>
          <leafValues>-0.18948495388031006 0.2272731512784958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 0.010078638792037964</internalNodes>
          <leafValues>-0.08662456274032593 0.38055163621902466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.0167757049202919</internalNodes>
          <leafValues>0.26876184344291687 -0.12184174358844757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.012682070955634117</internalNodes>
          <leafValues>-0.08680480718612671 0.39512473344802856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.005259234458208084</internalNodes>
          <leafValues>0.08174344152212143 -0.40146878361701965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.0062721241265535355</internalNodes>
          <leafValues>-0.08892624080181122 0.3390304446220398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.003529511857777834</internalNodes>
          <leafValues>0.17679883539676666 -0.14429177343845367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.002454537432640791</internalNodes>
          <leafValues>0.042592115700244904 -0.5540663599967957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.004744314588606358</internalNodes>
          <leafValues>-0.12944386899471283 0.18780367076396942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 0.10351473093032837</internalNodes>
          <leafValues>0.04162461683154106 -0.5455961227416992</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.003210031893104315</internalNodes>
          <leafValues>-0.14445114135742188 0.16602203249931335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 -0.001681327586993575</internalNodes>
          <leafValues>0.24757802486419678 -0.09135467559099197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.0006887316703796387</internalNodes>
          <leafValues>0.13857990503311157 -0.1784483790397644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.0073459567502141</internalNodes>
          <leafValues>-0.4273817837238312 0.05459887534379959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.0027561569586396217</internalNodes>
          <leafValues>0.24723830819129944 -0.09367876499891281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.004898207262158394</internalNodes>
          <leafValues>0.23590236902236938 -0.10010435432195663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 0.015044178813695908</internalNodes>
          <leafValues>-0.10080387443304062 0.27756330370903015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.0015593870775774121</internalNodes>
          <leafValues>-0.08756744116544724 0.24941623210906982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 -0.002503396710380912</internalNodes>
          <leafValues>0.3560730814933777 -0.0779639258980751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.001047849073074758</internalNodes>
          <leafValues>-0.38858509063720703 0.05886288359761238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.029594551771879196</internalNodes>
          <leafValues>-0.3953171968460083 0.053970932960510254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.21651244163513184</internalNodes>
          <leafValues>-0.4896169900894165 0.043731555342674255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.1617417186498642</internalNodes>
          <leafValues>-0.07428739964962006 0.35652345418930054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.011270563118159771</internalNodes>
          <leafValues>0.21903347969055176 -0.10997724533081055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.0011306171072646976</internalNodes>
          <leafValues>-0.11501693725585938 0.19413380324840546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0003057022695429623</internalNodes>
          <leafValues>0.05082361400127411 -0.4339730143547058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.011048632673919201</internalNodes>
          <leafValues>-0.09598485380411148 0.2356662005186081</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.026235461235046387</internalNodes>
          <leafValues>-0.3844108581542969 0.06954214721918106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.15329688787460327</internalNodes>
          <leafValues>-0.7336252927780151 0.025535505264997482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.08569978177547455</internalNodes>
          <leafValues>-0.6488527655601501 0.028766604140400887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.08300864696502686</internalNodes>
          <leafValues>-0.7275350689888 0.024800557643175125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.0028492528945207596</internalNodes>
          <leafValues>0.18740983307361603 -0.11788550019264221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.012038735672831535</internalNodes>
          <leafValues>-0.07533593475818634 0.2667127549648285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.018528975546360016</internalNodes>
          <leafValues>0.0289612989872694 -0.8069043159484863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.00021816851221956313</internalNodes>
          <leafValues>0.14724861085414886 -0.1363847255706787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.00022282211284618825</internalNodes>
          <leafValues>0.17123134434223175 -0.1306222528219223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.02530277892947197</internalNodes>
          <leafValues>-0.3883671462535858 0.050960756838321686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.0040426612831652164</internalNodes>
          <leafValues>0.2511484920978546 -0.08751918375492096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0024828030727803707</internalNodes>
          <leafValues>0.20442385971546173 -0.09841179102659225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0018587359227240086</internalNodes>
          <leafValues>0.30107489228248596 -0.07011310011148453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.004432249814271927</internalNodes>
          <leafValues>-0.5503267049789429 0.03971201553940773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.012629625387489796</internalNodes>
          <leafValues>-0.07549695670604706 0.2758205235004425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 -0.011331146582961082</internalNodes>
          <leafValues>0.20881734788417816 -0.09957394748926163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 -0.0007251753704622388</internalNodes>
          <leafValues>0.17141759395599365 -0.1176968440413475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.00986130814999342</internalNodes>
          <leafValues>-0.5234380960464478 0.0373980887234211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.19219985604286194</internalNodes>
          <leafValues>-0.037544507533311844 0.5746504664421082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.05128444731235504</internalNodes>
          <leafValues>-0.043917637318372726 0.4431993067264557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.00493147037923336</internalNodes>
          <leafValues>0.1697603166103363 -0.11677487194538116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.00040603330126032233</internalNodes>
          <leafValues>0.14437761902809143 -0.13954788446426392</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.037356480956077576</internalNodes>
          <leafValues>-0.060019344091415405 0.32575932145118713</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1825381517410278</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 31 -0.012589255347847939</internalNodes>
          <leafValues>0.28082555532455444 -0.13316960632801056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.024431783705949783</internalNodes>
          <leafValues>0.25457316637039185 -0.12149760127067566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0007672203937545419</internalNodes>
          <leafValues>-0.47051259875297546 0.05758170783519745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.014878258109092712</internalNodes>
          <leafValues>0.05692823603749275 -0.4304693639278412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.04924628883600235</internalNodes>
          <leafValues>-0.05231098085641861 0.500623881816864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.0014923401176929474</internalNodes>
          <leafValues>0.2167312204837799 -0.10974771529436111</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.016103573143482208</internalNodes>
          <leafValues>0.2320377230644226 -0.09587414562702179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.03908673673868179</internalNodes>
          <leafValues>0.0533653125166893 -0.4474802017211914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.02923654392361641</internalNodes>
          <leafValues>0.4258959889411926 -0.060306597501039505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.008797379210591316</internalNodes>
          <leafValues>0.27447474002838135 -0.08549731969833374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.0022984466049820185</internalNodes>
          <leafValues>0.23236830532550812 -0.105605348944664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.011040015146136284</internalNodes>
          <leafValues>0.19403785467147827 -0.1198892667889595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 -0.0034756851382553577</internalNodes>
          <leafValues>0.22479332983493805 -0.09992752969264984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.00323938624933362</internalNodes>
          <leafValues>0.15910115838050842 -0.18023724853992462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.005522741936147213</internalNodes>
          <leafValues>0.172984778881073 -0.13018375635147095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.14231663942337036</internalNodes>
          <leafValues>-0.76395583152771 0.029119480401277542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.0005030549364164472</internalNodes>
          <leafValues>-0.4881420433521271 0.037038322538137436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.0023397859185934067</internalNodes>
          <leafValues>0.1989201009273529 -0.10732836276292801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 0.095102459192276</internalNodes>
          <leafValues>0.03634820878505707 -0.6023651957511902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 5.41137924301438e-05</internalNodes>
          <leafValues>-0.1508316993713379 0.12602092325687408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 0.048248328268527985</internalNodes>
          <leafValues>-0.04630124568939209 0.42480018734931946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.013831687159836292</internalNodes>
          <leafValues>0.22329813241958618 -0.09154106676578522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.004837114363908768</internalNodes>
          <leafValues>0.1120666116476059 -0.1904280036687851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.002345321699976921</internalNodes>
          <leafValues>0.16701015830039978 -0.11493532359600067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.0014472957700490952</internalNodes>
          <leafValues>-0.08773636817932129 0.22346997261047363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.0025703427381813526</internalNodes>
          <leafValues>0.07558941841125488 -0.2739015817642212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 0.00323792384006083</internalNodes>
          <leafValues>-0.06950309872627258 0.2641640603542328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.030901458114385605</internalNodes>
          <leafValues>-0.05433158576488495 0.34907039999961853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.005966339260339737</internalNodes>
          <leafValues>0.1443333774805069 -0.13198482990264893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0027604775968939066</internalNodes>
          <leafValues>0.2254572957754135 -0.10222043842077255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0014965011505410075</internalNodes>
          <leafValues>0.03744257986545563 -0.5335760712623596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.0015780824469402432</internalNodes>
          <leafValues>0.20218059420585632 -0.09876766800880432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 -0.00360629940405488</internalNodes>
          <leafValues>0.12971781194210052 -0.14359784126281738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.003523498773574829</internalNodes>
          <leafValues>-0.15095765888690948 0.16849666833877563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.010310759767889977</internalNodes>
          <leafValues>-0.6353247761726379 0.028451265767216682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.0005895051290281117</internalNodes>
          <leafValues>-0.09761908650398254 0.1718643754720688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.11317936331033707</internalNodes>
          <leafValues>0.6976659893989563 -0.025949394330382347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.013041455298662186</internalNodes>
          <leafValues>0.04159596934914589 -0.45848309993743896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.14435595273971558</internalNodes>
          <leafValues>0.47850507497787476 -0.03947443887591362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.002832747297361493</internalNodes>
          <leafValues>0.16219359636306763 -0.10781816393136978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 -0.005310383625328541</internalNodes>
          <leafValues>0.18871936202049255 -0.09811266511678696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.0017711102264001966</internalNodes>
          <leafValues>0.0572134405374527 -0.3380964696407318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.030590733513236046</internalNodes>
          <leafValues>-0.06886649131774902 0.2458626627922058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.017193619161844254</internalNodes>
          <leafValues>0.31470075249671936 -0.06440205127000809</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 -0.06265958398580551</internalNodes>
          <leafValues>-0.6047720909118652 0.030335109680891037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0004639263788703829</internalNodes>
          <leafValues>-0.29689157009124756 0.051836565136909485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.0005235468270257115</internalNodes>
          <leafValues>-0.12468050420284271 0.1440514177083969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.004433705937117338</internalNodes>
          <leafValues>0.133157417178154 -0.12507818639278412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.0008867088472470641</internalNodes>
          <leafValues>0.2892036437988281 -0.05662507563829422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.021357744932174683</internalNodes>
          <leafValues>0.3338839113712311 -0.046312715858221054</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2909462451934814</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 208 -0.0016320226714015007</internalNodes>
          <leafValues>0.18083707988262177 -0.2270677089691162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.007121202535927296</internalNodes>
          <leafValues>0.09080168604850769 -0.3102435767650604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0006374939111992717</internalNodes>
          <leafValues>-0.39473870396614075 0.06390344351530075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.02980625256896019</internalNodes>
          <leafValues>0.38308990001678467 -0.07167434692382812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.030767349526286125</internalNodes>
          <leafValues>-0.07506168633699417 0.33032265305519104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.03493581339716911</internalNodes>
          <leafValues>0.04485591500997543 -0.6490445733070374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.013742230832576752</internalNodes>
          <leafValues>0.27342644333839417 -0.10235875844955444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 0.04199177771806717</internalNodes>
          <leafValues>-0.04526648297905922 0.5561894774436951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.00016410335956607014</internalNodes>
          <leafValues>-0.15678571164608002 0.14310336112976074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 0.021699119359254837</internalNodes>
          <leafValues>-0.07402431219816208 0.27124953269958496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.012518441304564476</internalNodes>
          <leafValues>0.21988888084888458 -0.09679950773715973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 0.0037808669731020927</internalNodes>
          <leafValues>-0.1289534866809845 0.1545909345149994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.0004393038689158857</internalNodes>
          <leafValues>-0.1905231475830078 0.10860259085893631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.01782391592860222</internalNodes>
          <leafValues>0.03988027572631836 -0.5237249732017517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0027193857822567225</internalNodes>
          <leafValues>0.17986151576042175 -0.10858994722366333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.09528206288814545</internalNodes>
          <leafValues>-0.558861494064331 0.038229286670684814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.010382866486907005</internalNodes>
          <leafValues>0.1561271697282791 -0.12258805334568024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.046044476330280304</internalNodes>
          <leafValues>0.04181336984038353 -0.5660526156425476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.011969032697379589</internalNodes>
          <leafValues>0.28111395239830017 -0.07251276820898056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.04193667322397232</internalNodes>
          <leafValues>-0.6570870280265808 0.03087157942354679</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.01150045171380043</internalNodes>
          <leafValues>-0.5303497910499573 0.03017648123204708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.0023787864483892918</internalNodes>
          <leafValues>0.26224973797798157 -0.06914892792701721</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 0.004174312110990286</internalNodes>
          <leafValues>-0.05200490728020668 0.34741681814193726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.0014516047667711973</internalNodes>
          <leafValues>0.059667862951755524 -0.30826881527900696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.022720014676451683</internalNodes>
          <leafValues>0.30465808510780334 -0.06159922853112221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.001983687747269869</internalNodes>
          <leafValues>-0.07563364505767822 0.23705968260765076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 -0.000658036267850548</internalNodes>
          <leafValues>0.16885584592819214 -0.10501611977815628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.0008785889949649572</internalNodes>
          <leafValues>0.022341884672641754 -0.7937657833099365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 -0.018267713487148285</internalNodes>
          <leafValues>0.15609756112098694 -0.1167587861418724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.01744275912642479</internalNodes>
          <leafValues>0.2145838588476181 -0.1191597580909729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.001260247896425426</internalNodes>
          <leafValues>-0.3019067049026489 0.06341429054737091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.011618443764746189</internalNodes>
          <leafValues>0.29611942172050476 -0.07685230672359467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 0.0009396154782734811</internalNodes>
          <leafValues>-0.09514801949262619 0.19304166734218597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.004301845096051693</internalNodes>
          <leafValues>0.05118710175156593 -0.34348341822624207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.5388822555541992</internalNodes>
          <leafValues>-0.6116878986358643 0.027755863964557648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.00031003501499071717</internalNodes>
          <leafValues>-0.11179762333631516 0.170121431350708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.04687363654375076</internalNodes>
          <leafValues>0.025141311809420586 -0.7806246280670166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.004840973764657974</internalNodes>
          <leafValues>0.47760775685310364 -0.043311070650815964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.003354795277118683</internalNodes>
          <leafValues>0.19061677157878876 -0.09054449200630188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 -0.007228733040392399</internalNodes>
          <leafValues>0.1620413213968277 -0.11122074723243713</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.006819861009716988</internalNodes>
          <leafValues>0.17552050948143005 -0.11458933353424072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.06281043589115143</internalNodes>
          <leafValues>-0.9124057292938232 0.020049791783094406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.002716377377510071</internalNodes>
          <leafValues>0.1962098330259323 -0.09657340496778488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.005494077689945698</internalNodes>
          <leafValues>0.04518120735883713 -0.4128648340702057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.004441935569047928</internalNodes>
          <leafValues>0.43749985098838806 -0.044969215989112854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.001477770390920341</internalNodes>
          <leafValues>0.09151524305343628 -0.19825442135334015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.0009043421014212072</internalNodes>
          <leafValues>-0.13872139155864716 0.16820576786994934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.058745644986629486</internalNodes>
          <leafValues>-0.7659397721290588 0.022410448640584946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.004922402091324329</internalNodes>
          <leafValues>-0.41136404871940613 0.038320548832416534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0018258151831105351</internalNodes>
          <leafValues>0.041722699999809265 -0.3914777338504791</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3939502239227295</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 208 -0.005131528712809086</internalNodes>
          <leafValues>0.21855966746807098 -0.1754816770553589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.00256345234811306</internalNodes>
          <leafValues>-0.17134924232959747 0.18641549348831177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.048241399228572845</internalNodes>
          <leafValues>-0.06770060211420059 0.39201632142066956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0028236915823072195</internalNodes>
          <leafValues>0.16492962837219238 -0.15540039539337158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.020672770217061043</internalNodes>
          <leafValues>-0.07639514654874802 0.2815192639827728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 0.016580600291490555</internalNodes>
          <leafValues>-0.08024298399686813 0.27302274107933044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.004090649541467428</internalNodes>
          <leafValues>0.041082438081502914 -0.5307297706604004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.02944057434797287</internalNodes>
          <leafValues>0.19651828706264496 -0.11117013543844223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0013974395114928484</internalNodes>
          <leafValues>0.050700221210718155 -0.447593629360199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.001786489854566753</internalNodes>
          <leafValues>-0.05900203436613083 0.3778074085712433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.06273449957370758</internalNodes>
          <leafValues>-0.44869980216026306 0.04836666211485863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.034580573439598083</internalNodes>
          <leafValues>0.36363860964775085 -0.06348185986280441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.0043864077888429165</internalNodes>
          <leafValues>0.07743826508522034 -0.2724911570549011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.012376075610518456</internalNodes>
          <leafValues>-0.08024769276380539 0.24972958862781525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.00782938115298748</internalNodes>
          <leafValues>-0.3663518726825714 0.05857442691922188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0007732158992439508</internalNodes>
          <leafValues>-0.16248075664043427 0.12012924253940582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.008951757103204727</internalNodes>
          <leafValues>0.19092650711536407 -0.10062737762928009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.006179987918585539</internalNodes>
          <leafValues>-0.08933816105127335 0.21403691172599792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 0.0427987277507782</internalNodes>
          <leafValues>-0.053507402539253235 0.3632230758666992</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.004271693993359804</internalNodes>
          <leafValues>0.05546440929174423 -0.34201478958129883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.17022155225276947</internalNodes>
          <leafValues>-0.4550349712371826 0.040517665445804596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.0013118423521518707</internalNodes>
          <leafValues>0.16992560029029846 -0.11293638497591019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.0100041963160038</internalNodes>
          <leafValues>0.038309451192617416 -0.4852179288864136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.03246365487575531</internalNodes>
          <leafValues>0.3532790541648865 -0.051009610295295715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.0049130721017718315</internalNodes>
          <leafValues>-0.40701109170913696 0.06857024878263474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.0006059723673388362</internalNodes>
          <leafValues>-0.4916088879108429 0.032677870243787766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.041569970548152924</internalNodes>
          <leafValues>0.021755030378699303 -0.6935722231864929</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0039307065308094025</internalNodes>
          <leafValues>-0.12263968586921692 0.1370311975479126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.020558658987283707</internalNodes>
          <leafValues>0.22315120697021484 -0.07250042259693146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.167631596326828</internalNodes>
          <leafValues>-0.7851038575172424 0.022654889151453972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.08564074337482452</internalNodes>
          <leafValues>-0.6597543954849243 0.020534956827759743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.0009269664296880364</internalNodes>
          <leafValues>0.15771184861660004 -0.106177918612957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0009499998996034265</internalNodes>
          <leafValues>0.06611400097608566 -0.28465360403060913</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -0.046872831881046295</internalNodes>
          <leafValues>0.1706153154373169 -0.09820199012756348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.0016600885428488255</internalNodes>
          <leafValues>0.17658567428588867 -0.1329580396413803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.05311807990074158</internalNodes>
          <leafValues>-0.5017447471618652 0.0360519178211689</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.0018740887753665447</internalNodes>
          <leafValues>0.11404337733983994 -0.16354221105575562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.010547458194196224</internalNodes>
          <leafValues>0.1828029900789261 -0.09709779173135757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.009227952919900417</internalNodes>
          <leafValues>-0.07244997471570969 0.26225903630256653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 -0.0006744396523572505</internalNodes>
          <leafValues>0.16999615728855133 -0.09369893372058868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 -0.197401762008667</internalNodes>
          <leafValues>-0.7773474454879761 0.02124178037047386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.007182006258517504</internalNodes>
          <leafValues>0.126109778881073 -0.12052096426486969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.0024125329218804836</internalNodes>
          <leafValues>-0.11576036363840103 0.14171363413333893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.011783048510551453</internalNodes>
          <leafValues>0.23254822194576263 -0.07539854198694229</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.38129639625549316</internalNodes>
          <leafValues>0.6065278053283691 -0.025601830333471298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.001643759896978736</internalNodes>
          <leafValues>-0.232934832572937 0.07522309571504593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.025315098464488983</internalNodes>
          <leafValues>-0.8922091722488403 0.016520963981747627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 -0.008882652968168259</internalNodes>
          <leafValues>0.14893776178359985 -0.10258837044239044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 0.005237794481217861</internalNodes>
          <leafValues>-0.07582782953977585 0.2242739498615265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.0026087546721100807</internalNodes>
          <leafValues>0.1168338730931282 -0.13382801413536072</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.140864610671997</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 99 0.001849949243478477</internalNodes>
          <leafValues>-0.21008099615573883 0.1626264601945877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.010174762457609177</internalNodes>
          <leafValues>-0.14115943014621735 0.19789382815361023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 -0.02936980128288269</internalNodes>
          <leafValues>0.42381715774536133 -0.06538314372301102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.07145588099956512</internalNodes>
          <leafValues>0.08675433695316315 -0.3007008135318756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.029484713450074196</internalNodes>
          <leafValues>0.22507768869400024 -0.1223997175693512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.004327348433434963</internalNodes>
          <leafValues>0.07392043620347977 -0.31629347801208496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.010273415595293045</internalNodes>
          <leafValues>0.275790810585022 -0.0814807191491127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 -0.014653587713837624</internalNodes>
          <leafValues>0.3371892273426056 -0.07086040824651718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.00022915779845789075</internalNodes>
          <leafValues>-0.3772776424884796 0.06224944442510605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.001886683632619679</internalNodes>
          <leafValues>0.24233825504779816 -0.10079680383205414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 0.008724327199161053</internalNodes>
          <leafValues>-0.08427850902080536 0.2627192437648773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.010733699426054955</internalNodes>
          <leafValues>0.038096971809864044 -0.5557054281234741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.011904014274477959</internalNodes>
          <leafValues>0.14800912141799927 -0.13639965653419495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0004908802220597863</internalNodes>
          <leafValues>0.0571838840842247 -0.33710798621177673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.0014271284453570843</internalNodes>
          <leafValues>0.18941502273082733 -0.10007216036319733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.01171738002449274</internalNodes>
          <leafValues>-0.5329305529594421 0.036474213004112244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.019862910732626915</internalNodes>
          <leafValues>-0.5115829706192017 0.03456151485443115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.0029973038472235203</internalNodes>
          <leafValues>-0.043287523090839386 0.4873330295085907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.010511549189686775</internalNodes>
          <leafValues>-0.05963054671883583 0.2932295799255371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 -0.007600801065564156</internalNodes>
          <leafValues>0.2126082330942154 -0.08110460638999939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.0006180162308737636</internalNodes>
          <leafValues>-0.13303014636039734 0.13116982579231262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.06015903502702713</internalNodes>
          <leafValues>-0.03615085035562515 0.49162307381629944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 -0.003574186470359564</internalNodes>
          <leafValues>0.15731799602508545 -0.11884303390979767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.009495431557297707</internalNodes>
          <leafValues>-0.08948495984077454 0.18648481369018555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.001291761640459299</internalNodes>
          <leafValues>0.16938984394073486 -0.0972750261425972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0008277539163827896</internalNodes>
          <leafValues>0.04112163931131363 -0.4085676372051239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.0012200879864394665</internalNodes>
          <leafValues>-0.4254356026649475 0.03922634571790695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 0.0012114422861486673</internalNodes>
          <leafValues>-0.09406924992799759 0.1897369772195816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.00062483613146469</internalNodes>
          <leafValues>-0.16807366907596588 0.1069716066122055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.045827433466911316</internalNodes>
          <leafValues>0.3605063259601593 -0.053282950073480606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.16146162152290344</internalNodes>
          <leafValues>-0.6221532225608826 0.03834270313382149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.010917233303189278</internalNodes>
          <leafValues>0.20171305537223816 -0.09390159696340561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.0023128660395741463</internalNodes>
          <leafValues>-0.10127302259206772 0.17533160746097565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.03812846913933754</internalNodes>
          <leafValues>0.1541357785463333 -0.12484704703092575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 0.04492687061429024</internalNodes>
          <leafValues>0.037812862545251846 -0.48846498131752014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 0.0003547905362211168</internalNodes>
          <leafValues>-0.12380732595920563 0.13766318559646606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.07145127654075623</internalNodes>
          <leafValues>0.23725169897079468 -0.07641162723302841</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.10317884385585785</internalNodes>
          <leafValues>-0.43942806124687195 0.04882210120558739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.020925844088196754</internalNodes>
          <leafValues>-0.3332350254058838 0.06070927903056145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.04800606146454811</internalNodes>
          <leafValues>-0.5456153750419617 0.02985544688999653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.02346169203519821</internalNodes>
          <leafValues>0.04022660106420517 -0.38510820269584656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.015248263254761696</internalNodes>
          <leafValues>0.21981988847255707 -0.08291996270418167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 0.007340301293879747</internalNodes>
          <leafValues>0.039441563189029694 -0.47565293312072754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0015248442068696022</internalNodes>
          <leafValues>0.14522439241409302 -0.11654382944107056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 -0.00017129408661276102</internalNodes>
          <leafValues>0.12942497432231903 -0.13811057806015015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.0003737719380296767</internalNodes>
          <leafValues>-0.14632248878479004 0.1329253911972046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.0018691535806283355</internalNodes>
          <leafValues>0.16515205800533295 -0.1164432242512703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 -0.0055160210467875</internalNodes>
          <leafValues>0.33285319805145264 -0.0532686747610569</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0014566055033355951</internalNodes>
          <leafValues>-0.5646332502365112 0.034077536314725876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.10824629664421082</internalNodes>
          <leafValues>0.026685798540711403 -0.5763858556747437</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3484060764312744</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 101 0.00014636359992437065</internalNodes>
          <leafValues>-0.2620390057563782 0.13863424956798553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 0.007212943397462368</internalNodes>
          <leafValues>-0.12998569011688232 0.22493976354599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.020738951861858368</internalNodes>
          <leafValues>-0.4560837745666504 0.0677582174539566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.0009361489210277796</internalNodes>
          <leafValues>-0.45635491609573364 0.05833584442734718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 0.07858819514513016</internalNodes>
          <leafValues>-0.04300248250365257 0.6028494834899902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.013273967429995537</internalNodes>
          <leafValues>-0.1120191290974617 0.22721488773822784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.00025260206894017756</internalNodes>
          <leafValues>0.07613035291433334 -0.2929896414279938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.01228130143135786</internalNodes>
          <leafValues>0.17476023733615875 -0.13639776408672333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.0352802500128746</internalNodes>
          <leafValues>0.33509695529937744 -0.06984572857618332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.0010371457319706678</internalNodes>
          <leafValues>0.050953999161720276 -0.45758187770843506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.0010302199516445398</internalNodes>
          <leafValues>0.2482132911682129 -0.09201498329639435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.005161061882972717</internalNodes>
          <leafValues>-0.07945124059915543 0.2689726650714874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.003193344920873642</internalNodes>
          <leafValues>-0.13988491892814636 0.15948256850242615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.0030692233704030514</internalNodes>
          <leafValues>0.043043915182352066 -0.5062456727027893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 -0.04049702733755112</internalNodes>
          <leafValues>0.3894056975841522 -0.05407321825623512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.0014295862056314945</internalNodes>
          <leafValues>-0.10039962828159332 0.21705390512943268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0025548802223056555</internalNodes>
          <leafValues>-0.11395181715488434 0.1625022292137146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.065405935049057</internalNodes>
          <leafValues>-0.36840641498565674 0.05215960741043091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.017108535394072533</internalNodes>
          <leafValues>0.2567385733127594 -0.10285881906747818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.03206457570195198</internalNodes>
          <leafValues>0.2746199369430542 -0.0881606936454773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.16681411862373352</internalNodes>
          <leafValues>0.02749701216816902 -0.7926655411720276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.0003915168344974518</internalNodes>
          <leafValues>0.089030921459198 -0.21521510183811188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.008703131228685379</internalNodes>
          <leafValues>0.18536359071731567 -0.10306476056575775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 -0.0031208419241011143</internalNodes>
          <leafValues>-0.49286001920700073 0.050713587552309036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.00810804683715105</internalNodes>
          <leafValues>0.1914161741733551 -0.10263311117887497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 0.025281991809606552</internalNodes>
          <leafValues>0.03408964350819588 -0.5724738240242004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.01297239400446415</internalNodes>
          <leafValues>-0.5486080646514893 0.03050917573273182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.0003224723332095891</internalNodes>
          <leafValues>0.194371297955513 -0.10043630003929138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 0.010720422491431236</internalNodes>
          <leafValues>0.02725922130048275 -0.6631636619567871</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.0012239334173500538</internalNodes>
          <leafValues>0.17566470801830292 -0.10310658067464828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.053543850779533386</internalNodes>
          <leafValues>-0.5281577110290527 0.032242417335510254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.014986582100391388</internalNodes>
          <leafValues>0.21477603912353516 -0.08884715288877487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.024017998948693275</internalNodes>
          <leafValues>0.24629560112953186 -0.0743839368224144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.037324413657188416</internalNodes>
          <leafValues>-0.6143457889556885 0.03190508857369423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.05183546245098114</internalNodes>
          <leafValues>-0.5964547991752625 0.02599889039993286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.04769592732191086</internalNodes>
          <leafValues>0.027410756796598434 -0.6000948548316956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.0018617059104144573</internalNodes>
          <leafValues>-0.09158902615308762 0.20852108299732208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.014565050601959229</internalNodes>
          <leafValues>0.031285881996154785 -0.6134430170059204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.04000980406999588</internalNodes>
          <leafValues>-0.061953697353601456 0.3352515399456024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.013989552855491638</internalNodes>
          <leafValues>-0.3196606934070587 0.0645875558257103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.0018606585217639804</internalNodes>
          <leafValues>0.21112267673015594 -0.0959191843867302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.0069280643947422504</internalNodes>
          <leafValues>0.17044682800769806 -0.11470283567905426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.11153542995452881</internalNodes>
          <leafValues>0.20888613164424896 -0.09330420941114426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.00859287939965725</internalNodes>
          <leafValues>0.1822444647550583 -0.12660107016563416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0004590637981891632</internalNodes>
          <leafValues>-0.6847075819969177 0.026712825521826744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.018667303025722504</internalNodes>
          <leafValues>-0.5825023055076599 0.026835177093744278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 -0.006985971704125404</internalNodes>
          <leafValues>0.20563873648643494 -0.08667553216218948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 0.0014074784703552723</internalNodes>
          <leafValues>-0.08772318065166473 0.2025822550058365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.0036047762259840965</internalNodes>
          <leafValues>0.3708120286464691 -0.05353333801031113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 0.07953841239213943</internalNodes>
          <leafValues>0.03333032503724098 -0.5876470804214478</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.0767700672149658</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 -0.007309452630579472</internalNodes>
          <leafValues>0.27242136001586914 -0.18262863159179688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.024521678686141968</internalNodes>
          <leafValues>-0.1204805076122284 0.3177178204059601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.006383293308317661</internalNodes>
          <leafValues>-0.16771049797534943 0.20756232738494873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.04062351584434509</internalNodes>
          <leafValues>-0.12554366886615753 0.26831483840942383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00047938915668055415</internalNodes>
          <leafValues>0.047921013087034225 -0.6468371748924255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.009702278301119804</internalNodes>
          <leafValues>0.18327198922634125 -0.1231316402554512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.040601491928100586</internalNodes>
          <leafValues>0.4057703912258148 -0.05495787039399147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 0.01734732836484909</internalNodes>
          <leafValues>-0.0682632252573967 0.3004489541053772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.0397617369890213</internalNodes>
          <leafValues>-0.06256315112113953 0.36355292797088623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.0015540727181360126</internalNodes>
          <leafValues>0.06244495138525963 -0.37198585271835327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 0.13842308521270752</internalNodes>
          <leafValues>0.027283892035484314 -0.7111513018608093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.00026289120432920754</internalNodes>
          <leafValues>0.057112835347652435 -0.33143100142478943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.003873986192047596</internalNodes>
          <leafValues>0.1716582477092743 -0.12381452322006226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.01628170721232891</internalNodes>
          <leafValues>0.03000470995903015 -0.7265395522117615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.0010692458599805832</internalNodes>
          <leafValues>0.17238499224185944 -0.12988780438899994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0018907710909843445</internalNodes>
          <leafValues>0.0365547314286232 -0.5745624899864197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.001131319790147245</internalNodes>
          <leafValues>0.1538529098033905 -0.13154232501983643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.024845555424690247</internalNodes>
          <leafValues>0.27126753330230713 -0.07480604201555252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 0.011916955932974815</internalNodes>
          <leafValues>-0.08769401162862778 0.2497713565826416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.008501991629600525</internalNodes>
          <leafValues>-0.4239666163921356 0.04899009317159653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -5.2871284424327314e-05</internalNodes>
          <leafValues>0.10334337502717972 -0.191360741853714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.010571777820587158</internalNodes>
          <leafValues>-0.052535414695739746 0.4202152490615845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.009171659126877785</internalNodes>
          <leafValues>0.20728090405464172 -0.09562408924102783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.006072724238038063</internalNodes>
          <leafValues>0.1897048056125641 -0.09927909076213837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 -0.0018698128405958414</internalNodes>
          <leafValues>0.22788724303245544 -0.08182190358638763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.010035712271928787</internalNodes>
          <leafValues>-0.48287636041641235 0.040936123579740524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.010553443804383278</internalNodes>
          <leafValues>-0.5941417813301086 0.030101099982857704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.015265747904777527</internalNodes>
          <leafValues>0.22611723840236664 -0.08522245287895203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.006255468353629112</internalNodes>
          <leafValues>0.19667117297649384 -0.09285426139831543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 0.06975851953029633</internalNodes>
          <leafValues>0.03234768658876419 -0.6209073066711426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0003695877967402339</internalNodes>
          <leafValues>0.15744748711585999 -0.12057168036699295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.002929459558799863</internalNodes>
          <leafValues>-0.371045857667923 0.05716002732515335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.00848653819411993</internalNodes>
          <leafValues>0.18508052825927734 -0.10781055688858032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.007202636916190386</internalNodes>
          <leafValues>0.15901339054107666 -0.13963066041469574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.041931845247745514</internalNodes>
          <leafValues>0.5422971844673157 -0.03944873437285423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 0.010611116886138916</internalNodes>
          <leafValues>-0.10276898741722107 0.19211366772651672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.004556399304419756</internalNodes>
          <leafValues>0.12459592521190643 -0.1498914510011673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.0029450515285134315</internalNodes>
          <leafValues>0.31302908062934875 -0.08076778054237366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.00043290870962664485</internalNodes>
          <leafValues>-0.4284656047821045 0.04392223432660103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 0.002069782931357622</internalNodes>
          <leafValues>-0.14382430911064148 0.12341228872537613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.06253238767385483</internalNodes>
          <leafValues>-0.04373965412378311 0.4161491096019745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 -0.0010339675936847925</internalNodes>
          <leafValues>0.16302400827407837 -0.12077676504850388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.0007128497236408293</internalNodes>
          <leafValues>-0.1503995805978775 0.12170615047216415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.07689674198627472</internalNodes>
          <leafValues>-0.06638259440660477 0.3405182659626007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.0017842662055045366</internalNodes>
          <leafValues>0.16611960530281067 -0.11345958709716797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.0024669920094311237</internalNodes>
          <leafValues>0.2034662961959839 -0.09058120101690292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.0017726682126522064</internalNodes>
          <leafValues>0.17615994811058044 -0.10038888454437256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.012264739722013474</internalNodes>
          <leafValues>-0.09715469181537628 0.18236249685287476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 0.038427744060754776</internalNodes>
          <leafValues>0.035664208233356476 -0.5131384134292603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.0018024938181042671</internalNodes>
          <leafValues>-0.3427461087703705 0.050772521644830704</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.0761632919311523</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 211 -0.0028865840286016464</internalNodes>
          <leafValues>0.22244024276733398 -0.184358611702919</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.002244506264105439</internalNodes>
          <leafValues>0.1641131490468979 -0.19233357906341553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.00761385727673769</internalNodes>
          <leafValues>-0.11348555982112885 0.25309833884239197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.069414421916008</internalNodes>
          <leafValues>-0.6230918169021606 0.042666032910346985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.015019235201179981</internalNodes>
          <leafValues>0.03771313652396202 -0.596691906452179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.0008805620018392801</internalNodes>
          <leafValues>0.18319040536880493 -0.1307123303413391</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.004966498352587223</internalNodes>
          <leafValues>0.0717126801609993 -0.3532317280769348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.00038956693606451154</internalNodes>
          <leafValues>-0.4524255394935608 0.05050136148929596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.003542242804542184</internalNodes>
          <leafValues>0.1531362384557724 -0.15031562745571136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.01668356917798519</internalNodes>
          <leafValues>-0.09360766410827637 0.2720475196838379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.004147635772824287</internalNodes>
          <leafValues>-0.307064950466156 0.07704275101423264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.0016883271746337414</internalNodes>
          <leafValues>-0.1885625272989273 0.11730661988258362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.002391697373241186</internalNodes>
          <leafValues>-0.09886616468429565 0.22673830389976501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.0006917344871908426</internalNodes>
          <leafValues>-0.3372488021850586 0.05749237537384033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.019068755209445953</internalNodes>
          <leafValues>0.22789393365383148 -0.09152806550264359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.08582572638988495</internalNodes>
          <leafValues>-0.5544688105583191 0.042538419365882874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.005796873942017555</internalNodes>
          <leafValues>0.23674480617046356 -0.10677960515022278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.005559999030083418</internalNodes>
          <leafValues>0.04117552191019058 -0.4941456913948059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.0011948220198974013</internalNodes>
          <leafValues>0.1846504658460617 -0.10876688361167908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.18647268414497375</internalNodes>
          <leafValues>0.0870484933257103 -0.23224444687366486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.013077707961201668</internalNodes>
          <leafValues>0.2027062177658081 -0.10887249559164047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.0036666158121079206</internalNodes>
          <leafValues>-0.11449259519577026 0.20710335671901703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.004777740687131882</internalNodes>
          <leafValues>0.19076785445213318 -0.10759241133928299</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 0.019030457362532616</internalNodes>
          <leafValues>-0.030273275449872017 0.6629126071929932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 -0.002773695159703493</internalNodes>
          <leafValues>0.308600515127182 -0.06451801210641861</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.00349588505923748</internalNodes>
          <leafValues>-0.0663953348994255 0.375328004360199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.0007098520873114467</internalNodes>
          <leafValues>-0.32588493824005127 0.06452565640211105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 0.0197472982108593</internalNodes>
          <leafValues>-0.05101636424660683 0.3806178569793701</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.017348792403936386</internalNodes>
          <leafValues>-0.632981538772583 0.03581341728568077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.00017443929391447455</internalNodes>
          <leafValues>0.05391952767968178 -0.34896421432495117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.015333760529756546</internalNodes>
          <leafValues>0.17285113036632538 -0.10800264775753021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.04961599409580231</internalNodes>
          <leafValues>0.41900789737701416 -0.047353025525808334</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.00722661055624485</internalNodes>
          <leafValues>-0.5081520676612854 0.04364725574851036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.0025356588885188103</internalNodes>
          <leafValues>-0.1053856760263443 0.1878335326910019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 0.06516771018505096</internalNodes>
          <leafValues>0.04181826487183571 -0.5984892845153809</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.012671718373894691</internalNodes>
          <leafValues>0.27962130308151245 -0.06950803846120834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 -0.010560109280049801</internalNodes>
          <leafValues>0.199212908744812 -0.10142747312784195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 0.006557783577591181</internalNodes>
          <leafValues>-0.08596090972423553 0.24156571924686432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.0019801300950348377</internalNodes>
          <leafValues>0.21327421069145203 -0.0934666097164154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.014348015189170837</internalNodes>
          <leafValues>0.02928229235112667 -0.6849563121795654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.00014080191613174975</internalNodes>
          <leafValues>0.07676704972982407 -0.22915415465831757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.0008630238007754087</internalNodes>
          <leafValues>0.23872534930706024 -0.07974697649478912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.002951522823423147</internalNodes>
          <leafValues>0.17637981474399567 -0.1095525324344635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.0010486438404768705</internalNodes>
          <leafValues>0.1540098935365677 -0.1218094676733017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.01546071469783783</internalNodes>
          <leafValues>-0.34184399247169495 0.055120911449193954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.07176659256219864</internalNodes>
          <leafValues>-0.5469216108322144 0.03188474848866463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.006447531748563051</internalNodes>
          <leafValues>-0.07275889068841934 0.2753519117832184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.005657501984387636</internalNodes>
          <leafValues>-0.12704113125801086 0.16324245929718018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.12651729583740234</internalNodes>
          <leafValues>0.23853296041488647 -0.07808414101600647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 0.005202941596508026</internalNodes>
          <leafValues>-0.09230519086122513 0.2137545496225357</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2116914987564087</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 219 -0.0039685387164354324</internalNodes>
          <leafValues>0.17719149589538574 -0.2401045709848404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.0015002996660768986</internalNodes>
          <leafValues>0.1934128999710083 -0.15491019189357758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.01396806538105011</internalNodes>
          <leafValues>0.38201239705085754 -0.07933257520198822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.0005174498073756695</internalNodes>
          <leafValues>0.044997438788414 -0.6919693946838379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.020338306203484535</internalNodes>
          <leafValues>0.36432868242263794 -0.08205525577068329</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.062272556126117706</internalNodes>
          <leafValues>-0.05015835538506508 0.5269351005554199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.0010451966663822532</internalNodes>
          <leafValues>0.21605391800403595 -0.11424487829208374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.011502247303724289</internalNodes>
          <leafValues>0.03854326158761978 -0.6372414827346802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.008631296455860138</internalNodes>
          <leafValues>-0.1203407272696495 0.22169847786426544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 -0.005057265982031822</internalNodes>
          <leafValues>0.11945075541734695 -0.22485077381134033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 0.0008361969375982881</internalNodes>
          <leafValues>-0.09754342585802078 0.22591525316238403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.004147603176534176</internalNodes>
          <leafValues>-0.11517985165119171 0.18010686337947845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.00299872737377882</internalNodes>
          <leafValues>0.08615852892398834 -0.2732280194759369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 0.014775266870856285</internalNodes>
          <leafValues>0.028603818267583847 -0.7020982503890991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0003764686407521367</internalNodes>
          <leafValues>0.14746391773223877 -0.13824163377285004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.016851047053933144</internalNodes>
          <leafValues>-0.5383166670799255 0.036550357937812805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.0319671593606472</internalNodes>
          <leafValues>-0.7792361974716187 0.0219412874430418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 0.021356258541345596</internalNodes>
          <leafValues>0.037322964519262314 -0.4911842942237854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.02839374728500843</internalNodes>
          <leafValues>0.04408667981624603 -0.43268412351608276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.05096157640218735</internalNodes>
          <leafValues>-0.37211814522743225 0.050505198538303375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.014330623671412468</internalNodes>
          <leafValues>0.1569344401359558 -0.12652364373207092</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.032804835587739944</internalNodes>
          <leafValues>0.3261958360671997 -0.061281606554985046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.011035468429327011</internalNodes>
          <leafValues>0.26564061641693115 -0.09200427681207657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.03978341817855835</internalNodes>
          <leafValues>-0.4944881796836853 0.04296291619539261</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.0018362735863775015</internalNodes>
          <leafValues>-0.10272779315710068 0.2033277451992035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.00572219816967845</internalNodes>
          <leafValues>0.15215164422988892 -0.14061808586120605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.000976592069491744</internalNodes>
          <leafValues>-0.5437414646148682 0.03774811699986458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 0.04362016171216965</internalNodes>
          <leafValues>-0.056667573750019073 0.3962937891483307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.006418909411877394</internalNodes>
          <leafValues>-0.10809850692749023 0.1891658902168274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.001469078240916133</internalNodes>
          <leafValues>-0.10574460029602051 0.2058388739824295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 0.0014316041488200426</internalNodes>
          <leafValues>-0.1074124425649643 0.1978832185268402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.020342063158750534</internalNodes>
          <leafValues>-0.05597797781229019 0.35376179218292236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.000276021019089967</internalNodes>
          <leafValues>-0.44315415620803833 0.043586019426584244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.0008983539883047342</internalNodes>
          <leafValues>-0.06865087151527405 0.28248319029808044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.11920423060655594</internalNodes>
          <leafValues>-0.07555112987756729 0.2523331344127655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.0063263894990086555</internalNodes>
          <leafValues>0.061639465391635895 -0.3594147264957428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.0036481141578406096</internalNodes>
          <leafValues>0.197793647646904 -0.12346749752759933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.18421772122383118</internalNodes>
          <leafValues>0.028776681050658226 -0.689743161201477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.08294877409934998</internalNodes>
          <leafValues>0.4493544399738312 -0.04682191461324692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.0015482294838875532</internalNodes>
          <leafValues>0.17497630417346954 -0.11495137959718704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.00044985165004618466</internalNodes>
          <leafValues>0.06526050716638565 -0.2816127836704254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.15625548362731934</internalNodes>
          <leafValues>-0.5632252097129822 0.03115098550915718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.0989777147769928</internalNodes>
          <leafValues>0.033364083617925644 -0.5385636687278748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.027983510866761208</internalNodes>
          <leafValues>0.2788807153701782 -0.07178861647844315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.01641203463077545</internalNodes>
          <leafValues>0.22845084965229034 -0.08183985203504562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.006885996088385582</internalNodes>
          <leafValues>0.18234287202358246 -0.11555375903844833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.002245101844891906</internalNodes>
          <leafValues>-0.2268170416355133 0.08182541280984879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 0.0021981862373650074</internalNodes>
          <leafValues>0.062375906854867935 -0.3091696798801422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.03316003084182739</internalNodes>
          <leafValues>0.2936052978038788 -0.06892798840999603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.007866276428103447</internalNodes>
          <leafValues>0.04889389127492905 -0.40437838435173035</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.231967806816101</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 208 -0.004894784651696682</internalNodes>
          <leafValues>0.22181075811386108 -0.17684566974639893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.013635816052556038</internalNodes>
          <leafValues>0.18207132816314697 -0.16505102813243866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.035444460809230804</internalNodes>
          <leafValues>-0.549889862537384 0.04872957989573479</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.0048756650649011135</internalNodes>
          <leafValues>-0.07408294826745987 0.4104522466659546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0501905158162117</internalNodes>
          <leafValues>0.06341207772493362 -0.42163392901420593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0012621632777154446</internalNodes>
          <leafValues>0.18211406469345093 -0.13836030662059784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 0.02919725887477398</internalNodes>
          <leafValues>-0.06391719728708267 0.3859972059726715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.0033382177352905273</internalNodes>
          <leafValues>0.2691379189491272 -0.09247732162475586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.001042413292452693</internalNodes>
          <leafValues>0.13026279211044312 -0.18951702117919922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.0028281023260205984</internalNodes>
          <leafValues>0.038141828030347824 -0.5839635729789734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.04751397669315338</internalNodes>
          <leafValues>-0.05255373194813728 0.4694735109806061</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.003252644557505846</internalNodes>
          <leafValues>0.20127928256988525 -0.11368533968925476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.004450259730219841</internalNodes>
          <leafValues>0.21692360937595367 -0.1317557692527771</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.013632141053676605</internalNodes>
          <leafValues>0.3371950387954712 -0.06558682769536972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.0024132742546498775</internalNodes>
          <leafValues>-0.05690394714474678 0.36136406660079956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0008575081592425704</internalNodes>
          <leafValues>0.07541953027248383 -0.30202242732048035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0012290982995182276</internalNodes>
          <leafValues>-0.09664186835289001 0.22662237286567688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.00021238000772427768</internalNodes>
          <leafValues>0.05705588310956955 -0.3925284743309021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 -0.02743525430560112</internalNodes>
          <leafValues>-0.4119977355003357 0.04826692119240761</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.015011774376034737</internalNodes>
          <leafValues>-0.06627953797578812 0.32562488317489624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.007918424904346466</internalNodes>
          <leafValues>0.16301661729812622 -0.15447992086410522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.020224010571837425</internalNodes>
          <leafValues>-0.2719704508781433 0.07889013737440109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.09037043154239655</internalNodes>
          <leafValues>-0.6189455986022949 0.03325697034597397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.01346022542566061</internalNodes>
          <leafValues>-0.44236552715301514 0.043062176555395126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.030919086188077927</internalNodes>
          <leafValues>0.2919521927833557 -0.0762426108121872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.04553583636879921</internalNodes>
          <leafValues>0.19095845520496368 -0.10197023302316666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.02014412358403206</internalNodes>
          <leafValues>-0.07189980149269104 0.26877057552337646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 0.0033345636911690235</internalNodes>
          <leafValues>-0.09087631851434708 0.22347748279571533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 -0.020197156816720963</internalNodes>
          <leafValues>-0.3832109570503235 0.054587073624134064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.0009083638433367014</internalNodes>
          <leafValues>0.056863199919462204 -0.35439619421958923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 0.025027621537446976</internalNodes>
          <leafValues>-0.04460356384515762 0.48955586552619934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.006227211095392704</internalNodes>
          <leafValues>-0.07033513486385345 0.2822822034358978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.0023682275786995888</internalNodes>
          <leafValues>-0.12508969008922577 0.1656670719385147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.00741837453097105</internalNodes>
          <leafValues>0.19720573723316193 -0.11071950942277908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 -0.013939403928816319</internalNodes>
          <leafValues>0.22634127736091614 -0.0958956778049469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.01622983254492283</internalNodes>
          <leafValues>0.029308905825018883 -0.7379171848297119</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.11198623478412628</internalNodes>
          <leafValues>-0.07743755728006363 0.2648046314716339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.0025719348341226578</internalNodes>
          <leafValues>-0.3799256384372711 0.055938925594091415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.0021105045452713966</internalNodes>
          <leafValues>0.07049813866615295 -0.2609139382839203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.003903993871062994</internalNodes>
          <leafValues>-0.4025542438030243 0.047322168946266174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0012794660869985819</internalNodes>
          <leafValues>-0.0826246365904808 0.26975324749946594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.01266615092754364</internalNodes>
          <leafValues>0.03049689345061779 -0.6310614347457886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.06809651106595993</internalNodes>
          <leafValues>0.02351713925600052 -0.682468831539154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 -0.002267085947096348</internalNodes>
          <leafValues>0.18364927172660828 -0.11385451257228851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 0.02306215837597847</internalNodes>
          <leafValues>-0.11590074002742767 0.21799522638320923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.03946922719478607</internalNodes>
          <leafValues>0.028835630044341087 -0.6297509074211121</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.0006560462061315775</internalNodes>
          <leafValues>0.15193729102611542 -0.1199674904346466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.0005676433211192489</internalNodes>
          <leafValues>0.03666144609451294 -0.5412476658821106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.003918105270713568</internalNodes>
          <leafValues>0.11839377880096436 -0.17071384191513062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.01787850633263588</internalNodes>
          <leafValues>0.28009888529777527 -0.072012759745121</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>14 13 2 1 -1.0</_>
        <_>15 13 1 1 2.0</_>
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
        <_>18 2 2 2 -1.0</_>
        <_>19 2 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 2 2 -1.0</_>
        <_>2 9 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 2 3 -1.0</_>
        <_>3 16 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 17 2 3 -1.0</_>
        <_>2 17 1 3 2.0</_>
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
        <_>17 2 2 5 -1.0</_>
        <_>18 2 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 2 5 -1.0</_>
        <_>3 13 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 15 2 5 -1.0</_>
        <_>8 15 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 8 -1.0</_>
        <_>11 0 1 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 2 9 -1.0</_>
        <_>3 8 1 9 2.0</_>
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
        <_>2 1 2 11 -1.0</_>
        <_>3 1 1 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 2 11 -1.0</_>
        <_>1 6 1 11 2.0</_>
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
        <_>9 2 2 15 -1.0</_>
        <_>10 2 1 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 16 -1.0</_>
        <_>12 2 1 16 2.0</_>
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
        <_>11 15 4 1 -1.0</_>
        <_>13 15 2 1 2.0</_>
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
        <_>10 18 4 1 -1.0</_>
        <_>12 18 2 1 2.0</_>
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
        <_>3 4 4 2 -1.0</_>
        <_>5 4 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 4 2 -1.0</_>
        <_>14 13 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 4 3 -1.0</_>
        <_>4 11 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 4 4 -1.0</_>
        <_>18 2 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 4 4 -1.0</_>
        <_>5 11 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 4 5 -1.0</_>
        <_>2 3 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 4 5 -1.0</_>
        <_>2 13 2 5 2.0</_>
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
        <_>14 14 4 5 -1.0</_>
        <_>16 14 2 5 2.0</_>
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
        <_>3 9 4 7 -1.0</_>
        <_>5 9 2 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 7 -1.0</_>
        <_>9 9 2 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 4 7 -1.0</_>
        <_>4 13 2 7 2.0</_>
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
        <_>5 3 4 9 -1.0</_>
        <_>7 3 2 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 9 -1.0</_>
        <_>9 8 2 9 2.0</_>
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
        <_>2 5 4 10 -1.0</_>
        <_>4 5 2 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 4 10 -1.0</_>
        <_>2 10 2 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 4 11 -1.0</_>
        <_>2 2 2 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 4 12 -1.0</_>
        <_>16 8 2 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 4 14 -1.0</_>
        <_>8 4 2 14 2.0</_>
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
        <_>0 7 6 2 -1.0</_>
        <_>3 7 3 2 2.0</_>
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
        <_>1 5 6 3 -1.0</_>
        <_>4 5 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 6 3 -1.0</_>
        <_>15 14 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 4 -1.0</_>
        <_>11 0 3 4 2.0</_>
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
        <_>0 14 6 4 -1.0</_>
        <_>3 14 3 4 2.0</_>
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
        <_>5 6 6 11 -1.0</_>
        <_>8 6 3 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 6 12 -1.0</_>
        <_>15 7 3 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 6 14 -1.0</_>
        <_>13 2 3 14 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 6 15 -1.0</_>
        <_>4 5 3 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 6 15 -1.0</_>
        <_>15 5 3 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 6 19 -1.0</_>
        <_>15 0 3 19 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 6 20 -1.0</_>
        <_>12 0 3 20 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 8 2 -1.0</_>
        <_>11 2 4 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 8 3 -1.0</_>
        <_>8 0 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 8 3 -1.0</_>
        <_>15 3 4 3 2.0</_>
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
        <_>0 5 8 4 -1.0</_>
        <_>4 5 4 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 16 8 4 -1.0</_>
        <_>16 16 4 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 8 5 -1.0</_>
        <_>6 12 4 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 8 11 -1.0</_>
        <_>16 0 4 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 8 11 -1.0</_>
        <_>13 9 4 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 8 12 -1.0</_>
        <_>12 2 4 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 8 12 -1.0</_>
        <_>13 6 4 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 8 13 -1.0</_>
        <_>15 6 4 13 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 8 15 -1.0</_>
        <_>6 0 4 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 8 16 -1.0</_>
        <_>7 0 4 16 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 8 18 -1.0</_>
        <_>14 2 4 18 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 10 1 -1.0</_>
        <_>10 15 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 4 -1.0</_>
        <_>5 0 5 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 10 7 -1.0</_>
        <_>6 8 5 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 16 -1.0</_>
        <_>15 3 5 16 2.0</_>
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
        <_>8 18 12 1 -1.0</_>
        <_>14 18 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 12 4 -1.0</_>
        <_>10 2 6 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 12 4 -1.0</_>
        <_>6 13 6 4 2.0</_>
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
        <_>0 18 16 2 -1.0</_>
        <_>8 18 8 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 16 9 -1.0</_>
        <_>11 3 8 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 18 2 -1.0</_>
        <_>9 16 9 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 1 4 -1.0</_>
        <_>9 4 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 14 1 4 -1.0</_>
        <_>17 16 1 2 2.0</_>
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
        <_>4 10 1 6 -1.0</_>
        <_>4 13 1 3 2.0</_>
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
        <_>10 0 1 20 -1.0</_>
        <_>10 10 1 10 2.0</_>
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
        <_>18 10 2 2 -1.0</_>
        <_>18 11 2 1 2.0</_>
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
        <_>14 14 2 6 -1.0</_>
        <_>14 17 2 3 2.0</_>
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
        <_>6 0 3 6 -1.0</_>
        <_>6 3 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 3 6 -1.0</_>
        <_>0 11 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 3 8 -1.0</_>
        <_>1 12 3 4 2.0</_>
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
        <_>15 6 3 12 -1.0</_>
        <_>15 12 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 3 20 -1.0</_>
        <_>11 10 3 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 4 2 -1.0</_>
        <_>3 8 4 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 4 6 -1.0</_>
        <_>14 16 4 3 2.0</_>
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
        <_>15 1 5 2 -1.0</_>
        <_>15 2 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 5 2 -1.0</_>
        <_>0 3 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 5 2 -1.0</_>
        <_>8 15 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 5 2 -1.0</_>
        <_>9 16 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 15 5 2 -1.0</_>
        <_>15 16 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 5 4 -1.0</_>
        <_>7 7 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 5 4 -1.0</_>
        <_>0 10 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 5 4 -1.0</_>
        <_>15 11 5 2 2.0</_>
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
        <_>15 8 5 10 -1.0</_>
        <_>15 13 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 6 2 -1.0</_>
        <_>7 14 6 1 2.0</_>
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
        <_>4 10 6 4 -1.0</_>
        <_>4 12 6 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 6 6 -1.0</_>
        <_>0 11 6 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 10 -1.0</_>
        <_>14 5 6 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 7 2 -1.0</_>
        <_>4 2 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 7 4 -1.0</_>
        <_>2 5 7 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 7 4 -1.0</_>
        <_>1 9 7 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 7 6 -1.0</_>
        <_>0 14 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 7 8 -1.0</_>
        <_>3 15 7 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 7 10 -1.0</_>
        <_>0 10 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 8 2 -1.0</_>
        <_>3 16 8 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 8 4 -1.0</_>
        <_>12 9 8 2 2.0</_>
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
        <_>4 14 9 2 -1.0</_>
        <_>4 15 9 1 2.0</_>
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
        <_>3 0 10 2 -1.0</_>
        <_>3 1 10 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 10 2 -1.0</_>
        <_>9 1 10 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 10 6 -1.0</_>
        <_>4 9 10 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 10 20 -1.0</_>
        <_>4 10 10 10 2.0</_>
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
        <_>5 11 11 8 -1.0</_>
        <_>5 15 11 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 11 8 -1.0</_>
        <_>8 15 11 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 12 10 -1.0</_>
        <_>6 15 12 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 12 18 -1.0</_>
        <_>1 10 12 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 13 2 -1.0</_>
        <_>3 8 13 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 14 2 -1.0</_>
        <_>2 15 14 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 14 6 -1.0</_>
        <_>3 6 14 3 2.0</_>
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
        <_>1 4 14 16 -1.0</_>
        <_>1 12 14 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 16 15 2 -1.0</_>
        <_>3 17 15 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 15 10 -1.0</_>
        <_>4 12 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 16 6 -1.0</_>
        <_>0 16 16 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 16 10 -1.0</_>
        <_>0 14 16 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 16 16 -1.0</_>
        <_>1 11 16 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 16 17 4 -1.0</_>
        <_>1 18 17 2 2.0</_>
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
        <_>1 7 18 2 -1.0</_>
        <_>1 8 18 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 19 4 -1.0</_>
        <_>0 4 19 2 2.0</_>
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
        <_>0 11 3 1 -1.0</_>
        <_>1 11 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 3 1 -1.0</_>
        <_>8 16 1 1 3.0</_>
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
        <_>0 5 3 2 -1.0</_>
        <_>1 5 1 2 3.0</_>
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
        <_>1 7 3 3 -1.0</_>
        <_>2 7 1 3 3.0</_>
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
        <_>7 5 3 4 -1.0</_>
        <_>8 5 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 5 -1.0</_>
        <_>1 1 1 5 3.0</_>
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
        <_>1 6 3 5 -1.0</_>
        <_>2 6 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 3 5 -1.0</_>
        <_>2 15 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 3 6 -1.0</_>
        <_>2 2 1 6 3.0</_>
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
        <_>15 3 3 7 -1.0</_>
        <_>16 3 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 3 7 -1.0</_>
        <_>1 9 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 3 8 -1.0</_>
        <_>1 7 1 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 3 8 -1.0</_>
        <_>17 10 1 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 3 8 -1.0</_>
        <_>15 12 1 8 3.0</_>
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
        <_>12 2 3 9 -1.0</_>
        <_>13 2 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 6 3 9 -1.0</_>
        <_>18 6 1 9 3.0</_>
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
        <_>12 7 3 10 -1.0</_>
        <_>13 7 1 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 11 -1.0</_>
        <_>11 2 1 11 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 1 3 12 -1.0</_>
        <_>18 1 1 12 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 13 -1.0</_>
        <_>8 3 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 3 13 -1.0</_>
        <_>16 6 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 3 14 -1.0</_>
        <_>16 5 1 14 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 14 -1.0</_>
        <_>3 6 1 14 3.0</_>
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
        <_>5 1 3 16 -1.0</_>
        <_>6 1 1 16 3.0</_>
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
        <_>6 0 6 3 -1.0</_>
        <_>8 0 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 6 3 -1.0</_>
        <_>15 7 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 6 3 -1.0</_>
        <_>2 13 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 4 -1.0</_>
        <_>16 0 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 4 -1.0</_>
        <_>9 5 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 6 4 -1.0</_>
        <_>2 10 2 4 3.0</_>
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
        <_>1 4 6 6 -1.0</_>
        <_>3 4 2 6 3.0</_>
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
        <_>0 7 6 7 -1.0</_>
        <_>2 7 2 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 6 7 -1.0</_>
        <_>2 9 2 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 8 -1.0</_>
        <_>7 4 2 8 3.0</_>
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
        <_>11 9 6 9 -1.0</_>
        <_>13 9 2 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 6 10 -1.0</_>
        <_>3 9 2 10 3.0</_>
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
        <_>6 6 6 14 -1.0</_>
        <_>8 6 2 14 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 15 -1.0</_>
        <_>9 2 2 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 17 -1.0</_>
        <_>9 2 2 17 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 18 -1.0</_>
        <_>10 2 2 18 3.0</_>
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
        <_>6 6 9 1 -1.0</_>
        <_>9 6 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 9 1 -1.0</_>
        <_>9 14 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 9 2 -1.0</_>
        <_>13 2 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 9 2 -1.0</_>
        <_>13 12 3 2 3.0</_>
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
        <_>7 12 9 3 -1.0</_>
        <_>10 12 3 3 3.0</_>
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
        <_>5 8 9 4 -1.0</_>
        <_>8 8 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 9 6 -1.0</_>
        <_>3 14 3 6 3.0</_>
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
        <_>11 7 9 12 -1.0</_>
        <_>14 7 3 12 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 12 1 -1.0</_>
        <_>12 7 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 12 1 -1.0</_>
        <_>6 13 4 1 3.0</_>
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
        <_>8 8 12 3 -1.0</_>
        <_>12 8 4 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 12 4 -1.0</_>
        <_>9 7 4 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 12 5 -1.0</_>
        <_>12 3 4 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 6 -1.0</_>
        <_>12 14 4 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 12 10 -1.0</_>
        <_>8 6 4 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 15 1 -1.0</_>
        <_>5 11 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 15 2 -1.0</_>
        <_>9 4 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 15 2 -1.0</_>
        <_>7 6 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 15 2 -1.0</_>
        <_>10 7 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 15 2 -1.0</_>
        <_>6 18 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 15 3 -1.0</_>
        <_>6 7 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 15 3 -1.0</_>
        <_>10 10 5 3 3.0</_>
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
        <_>0 13 15 7 -1.0</_>
        <_>5 13 5 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 15 10 -1.0</_>
        <_>10 0 5 10 3.0</_>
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
        <_>2 6 18 8 -1.0</_>
        <_>8 6 6 8 3.0</_>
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
        <_>0 0 18 16 -1.0</_>
        <_>6 0 6 16 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 1 3 -1.0</_>
        <_>0 1 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 13 1 3 -1.0</_>
        <_>18 14 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 13 1 3 -1.0</_>
        <_>19 14 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 1 6 -1.0</_>
        <_>16 2 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 1 6 -1.0</_>
        <_>1 11 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 1 6 -1.0</_>
        <_>2 12 1 2 3.0</_>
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
        <_>0 15 2 3 -1.0</_>
        <_>0 16 2 1 3.0</_>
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
        <_>15 7 2 9 -1.0</_>
        <_>15 10 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 2 9 -1.0</_>
        <_>1 11 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 3 3 -1.0</_>
        <_>3 1 3 1 3.0</_>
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
        <_>3 7 3 12 -1.0</_>
        <_>3 11 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 4 6 -1.0</_>
        <_>0 13 4 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 4 18 -1.0</_>
        <_>7 8 4 6 3.0</_>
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
        <_>8 4 5 6 -1.0</_>
        <_>8 6 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 5 6 -1.0</_>
        <_>0 7 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 5 9 -1.0</_>
        <_>15 8 5 3 3.0</_>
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
        <_>15 3 5 12 -1.0</_>
        <_>15 7 5 4 3.0</_>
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
        <_>7 10 6 3 -1.0</_>
        <_>7 11 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 6 6 -1.0</_>
        <_>8 3 6 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 6 6 -1.0</_>
        <_>1 7 6 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 6 6 -1.0</_>
        <_>14 9 6 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 9 -1.0</_>
        <_>0 5 6 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 9 -1.0</_>
        <_>14 6 6 3 3.0</_>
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
        <_>8 3 7 3 -1.0</_>
        <_>8 4 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 7 3 -1.0</_>
        <_>10 18 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 7 6 -1.0</_>
        <_>0 2 7 2 3.0</_>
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
        <_>5 2 8 3 -1.0</_>
        <_>5 3 8 1 3.0</_>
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
        <_>6 10 8 3 -1.0</_>
        <_>6 11 8 1 3.0</_>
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
        <_>5 16 8 3 -1.0</_>
        <_>5 17 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 8 6 -1.0</_>
        <_>12 5 8 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 8 6 -1.0</_>
        <_>12 15 8 2 3.0</_>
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
        <_>6 0 9 3 -1.0</_>
        <_>6 1 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 9 3 -1.0</_>
        <_>9 11 9 1 3.0</_>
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
        <_>11 14 9 6 -1.0</_>
        <_>11 16 9 2 3.0</_>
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
        <_>0 4 10 3 -1.0</_>
        <_>0 5 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 10 3 -1.0</_>
        <_>2 8 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 10 3 -1.0</_>
        <_>4 12 10 1 3.0</_>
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
        <_>3 3 11 6 -1.0</_>
        <_>3 5 11 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 11 9 -1.0</_>
        <_>0 14 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 11 9 -1.0</_>
        <_>9 14 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 11 15 -1.0</_>
        <_>3 9 11 5 3.0</_>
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
        <_>0 15 12 3 -1.0</_>
        <_>0 16 12 1 3.0</_>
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
        <_>0 1 13 6 -1.0</_>
        <_>0 3 13 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 13 6 -1.0</_>
        <_>6 3 13 2 3.0</_>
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
        <_>5 10 15 3 -1.0</_>
        <_>5 11 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 15 6 -1.0</_>
        <_>3 16 15 2 3.0</_>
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
        <_>0 2 16 6 -1.0</_>
        <_>0 4 16 2 3.0</_>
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
        <_>0 0 19 9 -1.0</_>
        <_>0 3 19 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 20 3 -1.0</_>
        <_>0 11 20 1 3.0</_>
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
        <_>16 0 2 2 -1.0</_>
        <_>17 0 1 1 2.0</_>
        <_>16 1 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 2 2 -1.0</_>
        <_>1 8 1 1 2.0</_>
        <_>0 9 1 1 2.0</_>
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
        <_>18 6 2 4 -1.0</_>
        <_>19 6 1 2 2.0</_>
        <_>18 8 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 2 4 -1.0</_>
        <_>2 14 1 2 2.0</_>
        <_>1 16 1 2 2.0</_>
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
        <_>12 1 2 6 -1.0</_>
        <_>13 1 1 3 2.0</_>
        <_>12 4 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 2 6 -1.0</_>
        <_>16 1 1 3 2.0</_>
        <_>15 4 1 3 2.0</_>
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
        <_>15 13 2 6 -1.0</_>
        <_>16 13 1 3 2.0</_>
        <_>15 16 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 10 -1.0</_>
        <_>1 1 1 5 2.0</_>
        <_>0 6 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 10 -1.0</_>
        <_>19 10 1 5 2.0</_>
        <_>18 15 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 14 -1.0</_>
        <_>9 3 1 7 2.0</_>
        <_>8 10 1 7 2.0</_>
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
        <_>4 2 4 2 -1.0</_>
        <_>6 2 2 1 2.0</_>
        <_>4 3 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 4 2 -1.0</_>
        <_>9 4 2 1 2.0</_>
        <_>7 5 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 4 2 -1.0</_>
        <_>3 5 2 1 2.0</_>
        <_>1 6 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 4 2 -1.0</_>
        <_>14 9 2 1 2.0</_>
        <_>12 10 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 4 2 -1.0</_>
        <_>15 12 2 1 2.0</_>
        <_>13 13 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 4 6 -1.0</_>
        <_>4 1 2 3 2.0</_>
        <_>2 4 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 4 10 -1.0</_>
        <_>6 2 2 5 2.0</_>
        <_>4 7 2 5 2.0</_>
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
        <_>1 2 4 16 -1.0</_>
        <_>3 2 2 8 2.0</_>
        <_>1 10 2 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 2 -1.0</_>
        <_>17 4 3 1 2.0</_>
        <_>14 5 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 6 2 -1.0</_>
        <_>16 5 3 1 2.0</_>
        <_>13 6 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 2 -1.0</_>
        <_>3 7 3 1 2.0</_>
        <_>0 8 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 6 4 -1.0</_>
        <_>7 1 3 2 2.0</_>
        <_>4 3 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 6 4 -1.0</_>
        <_>13 1 3 2 2.0</_>
        <_>10 3 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 6 4 -1.0</_>
        <_>17 1 3 2 2.0</_>
        <_>14 3 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 6 4 -1.0</_>
        <_>5 5 3 2 2.0</_>
        <_>2 7 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 6 -1.0</_>
        <_>5 1 3 3 2.0</_>
        <_>2 4 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 6 6 -1.0</_>
        <_>17 2 3 3 2.0</_>
        <_>14 5 3 3 2.0</_>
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
        <_>10 7 6 10 -1.0</_>
        <_>13 7 3 5 2.0</_>
        <_>10 12 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 12 -1.0</_>
        <_>17 0 3 6 2.0</_>
        <_>14 6 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 6 12 -1.0</_>
        <_>11 3 3 6 2.0</_>
        <_>8 9 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 14 -1.0</_>
        <_>9 0 3 7 2.0</_>
        <_>6 7 3 7 2.0</_>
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
        <_>8 1 6 16 -1.0</_>
        <_>11 1 3 8 2.0</_>
        <_>8 9 3 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 16 -1.0</_>
        <_>17 3 3 8 2.0</_>
        <_>14 11 3 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 8 4 -1.0</_>
        <_>8 8 4 2 2.0</_>
        <_>4 10 4 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 8 4 -1.0</_>
        <_>4 14 4 2 2.0</_>
        <_>0 16 4 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 8 6 -1.0</_>
        <_>16 12 4 3 2.0</_>
        <_>12 15 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 10 2 -1.0</_>
        <_>12 7 5 1 2.0</_>
        <_>7 8 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 10 2 -1.0</_>
        <_>7 16 5 1 2.0</_>
        <_>2 17 5 1 2.0</_>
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
        <_>10 5 10 4 -1.0</_>
        <_>15 5 5 2 2.0</_>
        <_>10 7 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 10 6 -1.0</_>
        <_>14 0 5 3 2.0</_>
        <_>9 3 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 10 10 -1.0</_>
        <_>11 7 5 5 2.0</_>
        <_>6 12 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 12 2 -1.0</_>
        <_>14 5 6 1 2.0</_>
        <_>8 6 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 14 2 -1.0</_>
        <_>7 0 7 1 2.0</_>
        <_>0 1 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 14 10 -1.0</_>
        <_>10 7 7 5 2.0</_>
        <_>3 12 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 16 4 -1.0</_>
        <_>9 2 8 2 2.0</_>
        <_>1 4 8 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 18 4 -1.0</_>
        <_>9 10 9 2 2.0</_>
        <_>0 12 9 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 18 6 -1.0</_>
        <_>10 6 9 3 2.0</_>
        <_>1 9 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 18 8 -1.0</_>
        <_>9 5 9 4 2.0</_>
        <_>0 9 9 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 10 -1.0</_>
        <_>10 7 9 5 2.0</_>
        <_>1 12 9 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 20 8 -1.0</_>
        <_>10 11 10 4 2.0</_>
        <_>0 15 10 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
