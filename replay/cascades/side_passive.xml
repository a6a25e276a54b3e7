<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9958395981042191</minHitRate>
    <maxFalseAlarm>0.6838305520458344</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>12</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode>
  </featureParams>
  <stageNum>16</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.435793161392212</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 0.012998692691326141</internalNodes>
          <leafValues>-0.6672402024269104 0.7628297209739685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.005174374207854271</internalNodes>
          <leafValues>0.5684645175933838 -0.6911847591400146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.0154417734593153</internalNodes>
          <leafValues>0.6703824400901794 -0.4879009425640106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.00030731086735613644</internalNodes>
          <leafValues>-0.6866589784622192 0.41053271293640137</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-0.914870023727417</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 0.02682235650718212</internalNodes>
          <leafValues>-0.5500970482826233 0.7975014448165894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.007567807100713253</internalNodes>
          <leafValues>0.5566397905349731 -0.5990349054336548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.010787248611450195</internalNodes>
          <leafValues>0.603436291217804 -0.5311233401298523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.030421460047364235</internalNodes>
          <leafValues>0.8063631057739258 -0.36917436122894287</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.112328052520752</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 0.03304316848516464</internalNodes>
          <leafValues>-0.4875061810016632 0.7022684812545776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.012740656733512878</internalNodes>
          <leafValues>0.6896904706954956 -0.49781137704849243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.0007417544256895781</internalNodes>
          <leafValues>-0.32797688245773315 0.7916374802589417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.0013076276518404484</internalNodes>
          <leafValues>-0.4843783974647522 0.5215380191802979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.029796965420246124</internalNodes>
          <leafValues>0.6917805671691895 -0.3205716609954834</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-0.8268312215805054</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 0.04064060002565384</internalNodes>
          <leafValues>-0.4187336266040802 0.6812729835510254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.0005666009383276105</internalNodes>
          <leafValues>-0.34514155983924866 0.678186297416687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.018606996163725853</internalNodes>
          <leafValues>0.6248073577880859 -0.4059493839740753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.029822733253240585</internalNodes>
          <leafValues>0.743500292301178 -0.2812182307243347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.00810322631150484</internalNodes>
          <leafValues>-0.3590201139450073 0.6242116093635559</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1781916618347168</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 43 -0.0035304143093526363</internalNodes>
          <leafValues>0.6216146349906921 -0.44891083240509033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.12862789630889893</internalNodes>
          <leafValues>-0.3465628921985626 0.6263090372085571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.023510320112109184</internalNodes>
          <leafValues>-0.4186314344406128 0.5570362210273743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.03105415403842926</internalNodes>
          <leafValues>-0.4020583927631378 0.5477174520492554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.013686955906450748</internalNodes>
          <leafValues>0.43797194957733154 -0.4913187623023987</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.1862998008728027</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 76 0.0025021249894052744</internalNodes>
          <leafValues>-0.2915094494819641 0.7110955119132996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.0016372955869883299</internalNodes>
          <leafValues>-0.2563304007053375 0.684268057346344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.03176185488700867</internalNodes>
          <leafValues>-0.3996811807155609 0.4722938537597656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.015223138965666294</internalNodes>
          <leafValues>0.4243517220020294 -0.48335376381874084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.009226718917489052</internalNodes>
          <leafValues>-0.5569337010383606 0.3322611451148987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.02402319572865963</internalNodes>
          <leafValues>0.792580783367157 -0.27530962228775024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.0013230114709585905</internalNodes>
          <leafValues>-0.22520703077316284 0.693256139755249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.004357881378382444</internalNodes>
          <leafValues>0.6419426202774048 -0.2222152203321457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.0007803586777299643</internalNodes>
          <leafValues>-0.21795859932899475 0.6522655487060547</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4298454523086548</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 79 0.0029176422394812107</internalNodes>
          <leafValues>-0.32841992378234863 0.5660547614097595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.012550477869808674</internalNodes>
          <leafValues>-0.3114030361175537 0.5941566228866577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.010122586041688919</internalNodes>
          <leafValues>0.34116530418395996 -0.4991164207458496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.027746181935071945</internalNodes>
          <leafValues>0.5996688604354858 -0.27416184544563293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.16830462217330933</internalNodes>
          <leafValues>-0.40959635376930237 0.3790279030799866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.010602551512420177</internalNodes>
          <leafValues>-0.3613963723182678 0.5041196942329407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.016624733805656433</internalNodes>
          <leafValues>0.7669745087623596 -0.2026650607585907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.002512335777282715</internalNodes>
          <leafValues>0.48980197310447693 -0.2794940769672394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.01404863502830267</internalNodes>
          <leafValues>-0.3215126395225525 0.4222851097583771</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.0746796131134033</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 43 -0.003392104059457779</internalNodes>
          <leafValues>0.48358267545700073 -0.41340172290802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 4.096904012840241e-05</internalNodes>
          <leafValues>-0.654685378074646 0.2834973931312561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.08709605038166046</internalNodes>
          <leafValues>-0.2972748279571533 0.6658304333686829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.013132218271493912</internalNodes>
          <leafValues>-0.3027326464653015 0.5307243466377258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.002919380087405443</internalNodes>
          <leafValues>0.4324060082435608 -0.3541886806488037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.011458538472652435</internalNodes>
          <leafValues>-0.41278478503227234 0.3695852756500244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.009563665837049484</internalNodes>
          <leafValues>0.62293541431427 -0.2085762917995453</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.0430891513824463</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 -0.003650674596428871</internalNodes>
          <leafValues>0.6053197383880615 -0.2838777005672455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.2625686228275299</internalNodes>
          <leafValues>-0.3884965479373932 0.5065070390701294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.013146599754691124</internalNodes>
          <leafValues>0.3910454213619232 -0.4440516233444214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.025170519948005676</internalNodes>
          <leafValues>0.5921822190284729 -0.24611730873584747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.01062752678990364</internalNodes>
          <leafValues>-0.18662716448307037 0.6919369697570801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0012095806887373328</internalNodes>
          <leafValues>0.5413660407066345 -0.22843872010707855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.001004871097393334</internalNodes>
          <leafValues>-0.220939502120018 0.6493405699729919</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.011335398070514202</internalNodes>
          <leafValues>0.68345707654953 -0.1817343533039093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.003967287018895149</internalNodes>
          <leafValues>-0.5121509432792664 0.30209678411483765</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-0.9060711860656738</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 47 -0.011211242526769638</internalNodes>
          <leafValues>0.4754036068916321 -0.33981209993362427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.021262096241116524</internalNodes>
          <leafValues>-0.3042253255844116 0.5109066963195801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.016390185803174973</internalNodes>
          <leafValues>0.45440033078193665 -0.37113338708877563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.01808077096939087</internalNodes>
          <leafValues>-0.4406506419181824 0.2897200882434845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.013736587017774582</internalNodes>
          <leafValues>0.41673094034194946 -0.3303055763244629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.061984822154045105</internalNodes>
          <leafValues>-0.3337623178958893 0.4659937024116516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.0017695327987894416</internalNodes>
          <leafValues>-0.26358911395072937 0.5565576553344727</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.4539237022399902</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 81 -0.017645983025431633</internalNodes>
          <leafValues>0.4184070825576782 -0.36931341886520386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.06787107139825821</internalNodes>
          <leafValues>-0.2265930026769638 0.5768609642982483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0026528052985668182</internalNodes>
          <leafValues>0.46637481451034546 -0.3099519908428192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.011499017477035522</internalNodes>
          <leafValues>-0.4251997172832489 0.31799787282943726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.03857751935720444</internalNodes>
          <leafValues>0.563440203666687 -0.2151767909526825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.05039313808083534</internalNodes>
          <leafValues>-0.27833613753318787 0.42825374007225037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.004748768638819456</internalNodes>
          <leafValues>-0.7157933712005615 0.18040375411510468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.0029730950482189655</internalNodes>
          <leafValues>0.19024357199668884 -0.6722847819328308</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.497846245765686</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 42 -0.005166471004486084</internalNodes>
          <leafValues>0.5780571103096008 -0.24426501989364624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.007371930405497551</internalNodes>
          <leafValues>0.2562490999698639 -0.5679371953010559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.008945913054049015</internalNodes>
          <leafValues>0.17369332909584045 -0.7341030240058899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.01822960376739502</internalNodes>
          <leafValues>0.3378317654132843 -0.38393402099609375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.001037847250699997</internalNodes>
          <leafValues>-0.28237035870552063 0.47776907682418823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0037339774426072836</internalNodes>
          <leafValues>-0.691861093044281 0.1789519190788269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.01741373911499977</internalNodes>
          <leafValues>-0.2363022267818451 0.529982328414917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.02097564935684204</internalNodes>
          <leafValues>-0.21783636510372162 0.625139594078064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.030746974050998688</internalNodes>
          <leafValues>0.48709097504615784 -0.2512590289115906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.001202222891151905</internalNodes>
          <leafValues>-0.24280855059623718 0.4435153007507324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.048123035579919815</internalNodes>
          <leafValues>-0.247965008020401 0.4384801983833313</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.2635719776153564</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 28 0.04691792279481888</internalNodes>
          <leafValues>-0.2649846076965332 0.48049306869506836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0019332540687173605</internalNodes>
          <leafValues>0.39037424325942993 -0.3329010009765625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.0019042256753891706</internalNodes>
          <leafValues>-0.38607704639434814 0.3299192786216736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.005415190942585468</internalNodes>
          <leafValues>-0.2275027632713318 0.5396695137023926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.006856909021735191</internalNodes>
          <leafValues>0.6189982295036316 -0.1699906438589096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.21325817704200745</internalNodes>
          <leafValues>0.5207417011260986 -0.1992153525352478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.01677720434963703</internalNodes>
          <leafValues>-0.24096637964248657 0.5003746747970581</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.000594943412579596</internalNodes>
          <leafValues>-0.7633385062217712 0.1458086222410202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.0005709287943318486</internalNodes>
          <leafValues>-0.30769985914230347 0.30844733119010925</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.2626357078552246</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 0.002067334484308958</internalNodes>
          <leafValues>-0.39445269107818604 0.31214144825935364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0019137864001095295</internalNodes>
          <leafValues>-0.3838682770729065 0.2835531532764435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.0037259599193930626</internalNodes>
          <leafValues>0.17741259932518005 -0.6690793037414551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.004853867460042238</internalNodes>
          <leafValues>0.4801254868507385 -0.24057142436504364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.0009400270064361393</internalNodes>
          <leafValues>-0.2105492800474167 0.5102906823158264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0013125119730830193</internalNodes>
          <leafValues>0.1638001799583435 -0.6936347484588623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.018861837685108185</internalNodes>
          <leafValues>0.22335712611675262 -0.41291314363479614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.06421002745628357</internalNodes>
          <leafValues>0.6023722887039185 -0.17616091668605804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0005529135232791305</internalNodes>
          <leafValues>-0.4527541399002075 0.24871955811977386</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.296377182006836</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 74 -0.0033869105391204357</internalNodes>
          <leafValues>0.5890210866928101 -0.2082107961177826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.003503565676510334</internalNodes>
          <leafValues>-0.18886953592300415 0.5841445326805115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.0445544496178627</internalNodes>
          <leafValues>0.156492680311203 -0.6953073143959045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.024208389222621918</internalNodes>
          <leafValues>-0.7639894485473633 0.13194407522678375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.01945200376212597</internalNodes>
          <leafValues>-0.297415554523468 0.3599952757358551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.09296083450317383</internalNodes>
          <leafValues>-0.21913787722587585 0.5134317874908447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.008726492524147034</internalNodes>
          <leafValues>-0.3468724191188812 0.36752551794052124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.0171373188495636</internalNodes>
          <leafValues>0.6584644913673401 -0.1659412384033203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.024890460073947906</internalNodes>
          <leafValues>0.23774302005767822 -0.45720744132995605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.008824451826512814</internalNodes>
          <leafValues>-0.29263752698898315 0.3276021480560303</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.3163461685180664</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 17 -0.009590942412614822</internalNodes>
          <leafValues>0.32702937722206116 -0.4091159999370575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.0031031162943691015</internalNodes>
          <leafValues>0.4291634261608124 -0.29778000712394714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.07779732346534729</internalNodes>
          <leafValues>-0.17055080831050873 0.5802366137504578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.004693371243774891</internalNodes>
          <leafValues>-0.19707122445106506 0.4842853844165802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.002595345489680767</internalNodes>
          <leafValues>0.1930694580078125 -0.55336594581604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.08747932314872742</internalNodes>
          <leafValues>-0.21192194521427155 0.47199463844299316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.009178020060062408</internalNodes>
          <leafValues>-0.4531717598438263 0.26066818833351135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.0005050622276030481</internalNodes>
          <leafValues>-0.26048266887664795 0.37568169832229614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.000831200391985476</internalNodes>
          <leafValues>0.5293304920196533 -0.16195616126060486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.006863771006464958</internalNodes>
          <leafValues>-0.2140926569700241 0.4463612735271454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0005759103805758059</internalNodes>
          <leafValues>0.13238929212093353 -0.6975057721138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.004831726662814617</internalNodes>
          <leafValues>0.15240886807441711 -0.5605172514915466</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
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
        <_>8 12 6 1 -1.0</_>
        <_>11 12 3 1 2.0</_>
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
        <_>34 10 6 3 -1.0</_>
        <_>37 10 3 3 2.0</_>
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
        <_>16 8 10 5 -1.0</_>
        <_>21 8 5 5 2.0</_>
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
        <_>18 4 1 2 -1.0</_>
        <_>18 5 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 1 14 -1.0</_>
        <_>0 7 1 7 2.0</_>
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
        <_>28 8 5 2 -1.0</_>
        <_>28 9 5 1 2.0</_>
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
        <_>26 10 7 6 -1.0</_>
        <_>26 13 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 6 9 6 -1.0</_>
        <_>24 9 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 9 6 -1.0</_>
        <_>4 13 9 3 2.0</_>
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
        <_>20 14 19 2 -1.0</_>
        <_>20 15 19 1 2.0</_>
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
        <_>10 0 29 6 -1.0</_>
        <_>10 3 29 3 2.0</_>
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
        <_>2 4 33 6 -1.0</_>
        <_>2 7 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 33 6 -1.0</_>
        <_>4 7 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 39 6 -1.0</_>
        <_>0 3 39 3 2.0</_>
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
        <_>28 10 3 3 -1.0</_>
        <_>29 10 1 3 3.0</_>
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
        <_>6 10 9 1 -1.0</_>
        <_>9 10 3 1 3.0</_>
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
        <_>16 10 9 5 -1.0</_>
        <_>19 10 3 5 3.0</_>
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
        <_>10 10 21 1 -1.0</_>
        <_>17 10 7 1 3.0</_>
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
        <_>30 10 1 3 -1.0</_>
        <_>30 11 1 1 3.0</_>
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
        <_>6 4 3 9 -1.0</_>
        <_>6 7 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 7 3 -1.0</_>
        <_>16 3 7 1 3.0</_>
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
        <_>14 6 13 3 -1.0</_>
        <_>14 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 15 3 -1.0</_>
        <_>14 5 15 1 3.0</_>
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
        <_>16 6 17 3 -1.0</_>
        <_>16 7 17 1 3.0</_>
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
        <_>18 12 19 3 -1.0</_>
        <_>18 13 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 21 3 -1.0</_>
        <_>8 7 21 1 3.0</_>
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
        <_>8 12 23 3 -1.0</_>
        <_>8 13 23 1 3.0</_>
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
        <_>6 12 27 3 -1.0</_>
        <_>6 13 27 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 31 3 -1.0</_>
        <_>4 13 31 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 31 9 -1.0</_>
        <_>0 7 31 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 31 15 -1.0</_>
        <_>4 5 31 5 3.0</_>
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
        <_>2 8 33 3 -1.0</_>
        <_>2 9 33 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 39 9 -1.0</_>
        <_>0 9 39 3 3.0</_>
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
        <_>30 6 10 6 -1.0</_>
        <_>35 6 5 3 2.0</_>
        <_>30 9 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
