<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9979609819015224</minHitRate>
    <maxFalseAlarm>0.609464621035367</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>50</maxWeakCount>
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
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.4900035858154297</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 241 -0.005652695894241333</internalNodes>
          <leafValues>0.4380268156528473 -0.28320762515068054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.010845435783267021</internalNodes>
          <leafValues>0.16981372237205505 -0.5123363137245178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.00922965258359909</internalNodes>
          <leafValues>0.3478376865386963 -0.19550220668315887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 -0.0006117791635915637</internalNodes>
          <leafValues>0.20040515065193176 -0.303600013256073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.023776346817612648</internalNodes>
          <leafValues>0.4245348572731018 -0.12244345247745514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0019448355305939913</internalNodes>
          <leafValues>0.33802008628845215 -0.15351596474647522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.010978024452924728</internalNodes>
          <leafValues>-0.12336676567792892 0.3788957893848419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0025405401829630136</internalNodes>
          <leafValues>0.40509355068206787 -0.13896919786930084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 0.05443129688501358</internalNodes>
          <leafValues>-0.04549608752131462 0.7872485518455505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.00024142314214259386</internalNodes>
          <leafValues>0.23746328055858612 -0.17597679793834686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0023129587061703205</internalNodes>
          <leafValues>-0.7617568969726562 0.05297211930155754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.006964821368455887</internalNodes>
          <leafValues>0.36604374647140503 -0.11905761063098907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.009783083572983742</internalNodes>
          <leafValues>-0.12835824489593506 0.4028760492801666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.01569133624434471</internalNodes>
          <leafValues>0.31109723448753357 -0.13101166486740112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.004349114373326302</internalNodes>
          <leafValues>-0.11057083308696747 0.3859996497631073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.001689811353571713</internalNodes>
          <leafValues>0.26754510402679443 -0.13728618621826172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.005136795341968536</internalNodes>
          <leafValues>0.24878685176372528 -0.1542380303144455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.0007189815514720976</internalNodes>
          <leafValues>0.21543578803539276 -0.16028502583503723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0004610838368535042</internalNodes>
          <leafValues>-0.4393558204174042 0.08471762388944626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.05793740600347519</internalNodes>
          <leafValues>-0.6024339199066162 0.05528339743614197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.013914371840655804</internalNodes>
          <leafValues>-0.12991909682750702 0.3076992630958557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 -0.020450949668884277</internalNodes>
          <leafValues>0.32214152812957764 -0.10260462760925293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 -0.01996731571853161</internalNodes>
          <leafValues>0.4033110439777374 -0.08361063152551651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.0053379833698272705</internalNodes>
          <leafValues>0.2141738384962082 -0.1853514015674591</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.0005494225770235062</internalNodes>
          <leafValues>0.08041376620531082 -0.42384764552116394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.0933723896741867</internalNodes>
          <leafValues>-0.5777243375778198 0.053351350128650665</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.2554597854614258</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 113 -0.004553293809294701</internalNodes>
          <leafValues>0.14659029245376587 -0.5558676719665527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.012300761416554451</internalNodes>
          <leafValues>0.35164740681648254 -0.20183616876602173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.007594997528940439</internalNodes>
          <leafValues>0.2853584587574005 -0.17804782092571259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.029319312423467636</internalNodes>
          <leafValues>0.4339637756347656 -0.10598447173833847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.01246141642332077</internalNodes>
          <leafValues>0.31818532943725586 -0.1384238451719284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 -0.006941191852092743</internalNodes>
          <leafValues>0.29284942150115967 -0.15132702887058258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 0.014425279572606087</internalNodes>
          <leafValues>-0.11730744689702988 0.42423269152641296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.006473994813859463</internalNodes>
          <leafValues>-0.12918129563331604 0.3352063000202179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.004422841593623161</internalNodes>
          <leafValues>0.33248284459114075 -0.12704862654209137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0005154652753844857</internalNodes>
          <leafValues>-0.7624843716621399 0.05656924471259117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 0.018236856907606125</internalNodes>
          <leafValues>-0.12557514011859894 0.28673607110977173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.010779307223856449</internalNodes>
          <leafValues>-0.09526298940181732 0.33456525206565857</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.006649930961430073</internalNodes>
          <leafValues>0.21427257359027863 -0.18477240204811096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.08348037302494049</internalNodes>
          <leafValues>0.2733882963657379 -0.12446992099285126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 -0.0015801056288182735</internalNodes>
          <leafValues>0.32911306619644165 -0.10851224511861801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.00199769320897758</internalNodes>
          <leafValues>0.24330203235149384 -0.1536586582660675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.0006833506631664932</internalNodes>
          <leafValues>0.25332364439964294 -0.15339012444019318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.00043185328831896186</internalNodes>
          <leafValues>0.05895209312438965 -0.5830302238464355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.000693752896040678</internalNodes>
          <leafValues>0.2026529312133789 -0.15461759269237518</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.01109580509364605</internalNodes>
          <leafValues>0.27025195956230164 -0.10830812156200409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.0013406691141426563</internalNodes>
          <leafValues>-0.12456259876489639 0.2642214894294739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.002843153662979603</internalNodes>
          <leafValues>0.2820311188697815 -0.11493674665689468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0002254651190014556</internalNodes>
          <leafValues>0.07526339590549469 -0.41667744517326355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.002175933448597789</internalNodes>
          <leafValues>0.26224285364151 -0.12100611627101898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.008509770035743713</internalNodes>
          <leafValues>0.33449944853782654 -0.08926570415496826</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.2417304515838623</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 396 -0.034670695662498474</internalNodes>
          <leafValues>0.4688616991043091 -0.10431917756795883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 0.07647864520549774</internalNodes>
          <leafValues>0.08653068542480469 -0.6465100646018982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.001205281587317586</internalNodes>
          <leafValues>0.2956579029560089 -0.14269527792930603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.0019132951274514198</internalNodes>
          <leafValues>-0.10466157644987106 0.3715651035308838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.0019559285137802362</internalNodes>
          <leafValues>0.1970568746328354 -0.19158633053302765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.004119369201362133</internalNodes>
          <leafValues>0.2480972707271576 -0.1428896188735962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.04082932323217392</internalNodes>
          <leafValues>0.548213541507721 -0.07165911793708801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 -0.007467356510460377</internalNodes>
          <leafValues>0.31960445642471313 -0.0965057983994484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.032845910638570786</internalNodes>
          <leafValues>-0.06340792775154114 0.5192186832427979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.0021030695643275976</internalNodes>
          <leafValues>0.26426267623901367 -0.11488991230726242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.003580288030207157</internalNodes>
          <leafValues>-0.08956515789031982 0.3898531198501587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.029783306643366814</internalNodes>
          <leafValues>0.1258845180273056 -0.25277432799339294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.0008298679022118449</internalNodes>
          <leafValues>0.2322404682636261 -0.13270927965641022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 0.014072655700147152</internalNodes>
          <leafValues>-0.08725132793188095 0.34518733620643616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.007975928485393524</internalNodes>
          <leafValues>0.31500789523124695 -0.1367904245853424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.18928733468055725</internalNodes>
          <leafValues>-0.06912931054830551 0.42462384700775146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 5.597366180154495e-05</internalNodes>
          <leafValues>-0.22434327006340027 0.13937395811080933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.03406984359025955</internalNodes>
          <leafValues>-0.8416810631752014 0.03276318311691284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.0032897507771849632</internalNodes>
          <leafValues>0.06515230983495712 -0.39060887694358826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.0080181285738945</internalNodes>
          <leafValues>0.21800926327705383 -0.13682585954666138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0015085430350154638</internalNodes>
          <leafValues>0.06004505604505539 -0.45347779989242554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 0.00027285050600767136</internalNodes>
          <leafValues>-0.14058642089366913 0.2054610550403595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.2022828906774521</internalNodes>
          <leafValues>0.032399773597717285 -0.830718994140625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.012185553088784218</internalNodes>
          <leafValues>0.33541083335876465 -0.10621583461761475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 -0.0024312350433319807</internalNodes>
          <leafValues>0.3323047161102295 -0.07505085319280624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.07135605812072754</internalNodes>
          <leafValues>0.038942839950323105 -0.6692511439323425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 -0.0017781098140403628</internalNodes>
          <leafValues>0.18580131232738495 -0.12977974116802216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.007122291252017021</internalNodes>
          <leafValues>0.23344919085502625 -0.11042580008506775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.0070000337436795235</internalNodes>
          <leafValues>0.2826789319515228 -0.09505991637706757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 -0.011793268844485283</internalNodes>
          <leafValues>0.27832019329071045 -0.10470152646303177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.00046017617569305</internalNodes>
          <leafValues>0.0488986074924469 -0.528127908706665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.10092178732156754</internalNodes>
          <leafValues>-0.815524160861969 0.026636235415935516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.00797438807785511</internalNodes>
          <leafValues>0.18309493362903595 -0.13867931067943573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0033878153190016747</internalNodes>
          <leafValues>0.26515328884124756 -0.09590733796358109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.0004833262355532497</internalNodes>
          <leafValues>0.1861751228570938 -0.13624833524227142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0010323041351512074</internalNodes>
          <leafValues>-0.3988194167613983 0.06205478310585022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 -0.00024363186093978584</internalNodes>
          <leafValues>0.22769533097743988 -0.11169116199016571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.0068159583024680614</internalNodes>
          <leafValues>0.19934263825416565 -0.11959521472454071</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.1722724437713623</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 396 -0.038567956537008286</internalNodes>
          <leafValues>0.47069689631462097 -0.10076861828565598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.011455994099378586</internalNodes>
          <leafValues>-0.15470434725284576 0.2796750068664551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.016482438892126083</internalNodes>
          <leafValues>0.10590451210737228 -0.40155264735221863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.000830519653391093</internalNodes>
          <leafValues>-0.5138044357299805 0.06090417876839638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 0.016696322709321976</internalNodes>
          <leafValues>-0.09334418177604675 0.40361618995666504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.006357579492032528</internalNodes>
          <leafValues>-0.14998625218868256 0.224797785282135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.009620714001357555</internalNodes>
          <leafValues>0.3232582211494446 -0.10062158107757568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.019416622817516327</internalNodes>
          <leafValues>0.3409345746040344 -0.09539400786161423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.014218615368008614</internalNodes>
          <leafValues>0.3594052195549011 -0.09193415939807892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0009043904137797654</internalNodes>
          <leafValues>0.19767792522907257 -0.17226025462150574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.02949460595846176</internalNodes>
          <leafValues>0.4737655222415924 -0.07291308045387268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.006168887950479984</internalNodes>
          <leafValues>0.28637200593948364 -0.10728823393583298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.0032724980264902115</internalNodes>
          <leafValues>-0.11353086680173874 0.2998267114162445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.00538821704685688</internalNodes>
          <leafValues>0.22255466878414154 -0.13214494287967682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.19584590196609497</internalNodes>
          <leafValues>-0.49364370107650757 0.06109081581234932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 0.005253451876342297</internalNodes>
          <leafValues>-0.10658922046422958 0.2586266100406647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.014949256554245949</internalNodes>
          <leafValues>0.3036842346191406 -0.08560127764940262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.007825266569852829</internalNodes>
          <leafValues>-0.1087762713432312 0.2605891823768616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.004704243503510952</internalNodes>
          <leafValues>0.2616991400718689 -0.104763925075531</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 -0.07546763122081757</internalNodes>
          <leafValues>-0.6106712818145752 0.043252602219581604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.003431332763284445</internalNodes>
          <leafValues>0.26428526639938354 -0.10023936629295349</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.0061405124142766</internalNodes>
          <leafValues>0.18628376722335815 -0.1319926679134369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.06855244934558868</internalNodes>
          <leafValues>-0.7673397064208984 0.03319568186998367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.0005404371186159551</internalNodes>
          <leafValues>-0.5745421051979065 0.03700442239642143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0008407875429838896</internalNodes>
          <leafValues>0.05316125974059105 -0.41620931029319763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.0054797520861029625</internalNodes>
          <leafValues>-0.06985644996166229 0.3431479334831238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 0.011610109359025955</internalNodes>
          <leafValues>-0.071365587413311 0.3148253560066223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 -0.0076407697051763535</internalNodes>
          <leafValues>0.216697558760643 -0.11658735573291779</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.03019084967672825</internalNodes>
          <leafValues>-0.4040099084377289 0.058509841561317444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.006523537449538708</internalNodes>
          <leafValues>-0.1043788269162178 0.24803312122821808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.006280755624175072</internalNodes>
          <leafValues>0.223207488656044 -0.15115642547607422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.019075892865657806</internalNodes>
          <leafValues>0.042317893356084824 -0.6310372352600098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.12152375280857086</internalNodes>
          <leafValues>-0.046820104122161865 0.5545498728752136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -6.108041998231784e-05</internalNodes>
          <leafValues>0.14573846757411957 -0.1794876754283905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 6.0682821640511975e-05</internalNodes>
          <leafValues>-0.13609716296195984 0.18525877594947815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.07000516355037689</internalNodes>
          <leafValues>0.043438129127025604 -0.568393886089325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.0028646416030824184</internalNodes>
          <leafValues>0.24167178571224213 -0.11582208424806595</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.1895884275436401</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 104 0.00041138549568131566</internalNodes>
          <leafValues>-0.27699965238571167 0.1717066764831543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.0367777980864048</internalNodes>
          <leafValues>-0.07841795682907104 0.4610821008682251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.004569708369672298</internalNodes>
          <leafValues>0.08136609941720963 -0.4937061369419098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.007632383145391941</internalNodes>
          <leafValues>-0.13266247510910034 0.2970743775367737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 2.3647200578125194e-05</internalNodes>
          <leafValues>-0.22224539518356323 0.15548132359981537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.01816064491868019</internalNodes>
          <leafValues>-0.1226443350315094 0.2840123176574707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.0009148599347099662</internalNodes>
          <leafValues>0.2677452564239502 -0.126742422580719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.0017280858010053635</internalNodes>
          <leafValues>-0.09920181334018707 0.321650892496109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 0.01816941425204277</internalNodes>
          <leafValues>-0.08729744702577591 0.3465214669704437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.017565827816724777</internalNodes>
          <leafValues>0.3931924104690552 -0.10246362537145615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.015634145587682724</internalNodes>
          <leafValues>0.2371957004070282 -0.14307737350463867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.008470101282000542</internalNodes>
          <leafValues>-0.10944566875696182 0.26131701469421387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.0035745808854699135</internalNodes>
          <leafValues>0.18266010284423828 -0.1522798240184784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.024016715586185455</internalNodes>
          <leafValues>0.32869774103164673 -0.08138713240623474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.0012962734326720238</internalNodes>
          <leafValues>0.200540691614151 -0.13045433163642883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.009284979663789272</internalNodes>
          <leafValues>0.27889734506607056 -0.08703016489744186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.004109641537070274</internalNodes>
          <leafValues>0.053047917783260345 -0.49097660183906555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.0192500501871109</internalNodes>
          <leafValues>-0.09378097206354141 0.2633172273635864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.0036378244403749704</internalNodes>
          <leafValues>0.3017021715641022 -0.08697277307510376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.00168512761592865</internalNodes>
          <leafValues>0.04944421350955963 -0.4914425015449524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.0028958048205822706</internalNodes>
          <leafValues>0.3123367428779602 -0.07813598960638046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.01157296821475029</internalNodes>
          <leafValues>0.1979314088821411 -0.1057232916355133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.004278321750462055</internalNodes>
          <leafValues>-0.0633566677570343 0.3199615180492401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.02181219309568405</internalNodes>
          <leafValues>0.36791160702705383 -0.05441215634346008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 -0.001161644933745265</internalNodes>
          <leafValues>0.17680680751800537 -0.12119283527135849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.014379331842064857</internalNodes>
          <leafValues>0.2403777837753296 -0.0905933529138565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.00042204742203466594</internalNodes>
          <leafValues>-0.5625022649765015 0.03938252106308937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 -2.01521506824065e-05</internalNodes>
          <leafValues>0.14706040918827057 -0.1406499445438385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.024717116728425026</internalNodes>
          <leafValues>0.27999812364578247 -0.08481696993112564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.03273225575685501</internalNodes>
          <leafValues>-0.6436631083488464 0.040555402636528015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.03177971392869949</internalNodes>
          <leafValues>-0.4429071545600891 0.04567745327949524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.014591341838240623</internalNodes>
          <leafValues>0.22906982898712158 -0.10679883509874344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.00019218551460653543</internalNodes>
          <leafValues>-0.16009460389614105 0.15420065820217133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.03074224293231964</internalNodes>
          <leafValues>0.030144119635224342 -0.67848801612854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 0.0017991793574765325</internalNodes>
          <leafValues>-0.07786775380373001 0.2852642238140106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 -0.0365055650472641</internalNodes>
          <leafValues>-0.40653660893440247 0.051916081458330154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.01546994037926197</internalNodes>
          <leafValues>-0.40165817737579346 0.045034363865852356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.005840902216732502</internalNodes>
          <leafValues>0.20876966416835785 -0.08741236478090286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.0013439137255772948</internalNodes>
          <leafValues>0.16332273185253143 -0.11827638745307922</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3118914365768433</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 396 -0.02658572420477867</internalNodes>
          <leafValues>0.34954822063446045 -0.12302824854850769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.02995571307837963</internalNodes>
          <leafValues>-0.07717978209257126 0.5160713195800781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.011623590253293514</internalNodes>
          <leafValues>0.2604369819164276 -0.1379600167274475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.00180620769970119</internalNodes>
          <leafValues>-0.20158754289150238 0.1897832602262497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -8.697459998074919e-05</internalNodes>
          <leafValues>0.16986048221588135 -0.18692214787006378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.032579030841588974</internalNodes>
          <leafValues>0.04777282103896141 -0.6610243320465088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -2.776175460894592e-05</internalNodes>
          <leafValues>0.154632568359375 -0.18897287547588348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.015540026128292084</internalNodes>
          <leafValues>-0.0982012152671814 0.30155524611473083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 -0.04594390094280243</internalNodes>
          <leafValues>0.32191821932792664 -0.09042787551879883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.004181675612926483</internalNodes>
          <leafValues>0.20597051084041595 -0.1524311751127243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.00039466540329158306</internalNodes>
          <leafValues>0.05965796113014221 -0.43363499641418457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.06453993916511536</internalNodes>
          <leafValues>-0.04178263992071152 0.6076782941818237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.0029664032626897097</internalNodes>
          <leafValues>0.07055050879716873 -0.36476507782936096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 -0.004210368730127811</internalNodes>
          <leafValues>0.20385286211967468 -0.12058734893798828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 -0.0249466635286808</internalNodes>
          <leafValues>0.6164817810058594 -0.036398082971572876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.020759403705596924</internalNodes>
          <leafValues>0.26708224415779114 -0.07930918782949448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.004292418248951435</internalNodes>
          <leafValues>0.21715152263641357 -0.1098841056227684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 0.06701333820819855</internalNodes>
          <leafValues>-0.05731313303112984 0.39032599329948425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.1184716671705246</internalNodes>
          <leafValues>0.2995471954345703 -0.08718043565750122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.0030478304252028465</internalNodes>
          <leafValues>0.2391783595085144 -0.09894518554210663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.003105686977505684</internalNodes>
          <leafValues>-0.4973345696926117 0.04883795976638794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.025898154824972153</internalNodes>
          <leafValues>0.3289625942707062 -0.0685235932469368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.006772059015929699</internalNodes>
          <leafValues>-0.08874001353979111 0.23582975566387177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.06907568871974945</internalNodes>
          <leafValues>0.035451047122478485 -0.6350451707839966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.005746455863118172</internalNodes>
          <leafValues>0.2362944334745407 -0.10152281820774078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 0.002504555741325021</internalNodes>
          <leafValues>-0.1300014853477478 0.14820362627506256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.010372604243457317</internalNodes>
          <leafValues>0.22412440180778503 -0.08770669251680374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.0027686026878654957</internalNodes>
          <leafValues>0.16637621819972992 -0.12846221029758453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.00046661225496791303</internalNodes>
          <leafValues>-0.1314142793416977 0.20451070368289948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.005386753939092159</internalNodes>
          <leafValues>0.20497047901153564 -0.09350398927927017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.04019666463136673</internalNodes>
          <leafValues>0.1714962273836136 -0.13117657601833344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.24721422791481018</internalNodes>
          <leafValues>0.4112086594104767 -0.061192795634269714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.015534299425780773</internalNodes>
          <leafValues>0.04486464336514473 -0.46667030453681946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.0173017717897892</internalNodes>
          <leafValues>0.560737133026123 -0.0363033302128315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.0045934091322124004</internalNodes>
          <leafValues>0.09582545608282089 -0.21285896003246307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.0019581138622015715</internalNodes>
          <leafValues>-0.25114932656288147 0.08030926436185837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.004128532484173775</internalNodes>
          <leafValues>0.05748111382126808 -0.3552130162715912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.004465471021831036</internalNodes>
          <leafValues>-0.048158589750528336 0.46107351779937744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.001042189309373498</internalNodes>
          <leafValues>-0.1027427390217781 0.1845838576555252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 0.03926105052232742</internalNodes>
          <leafValues>-0.0525147020816803 0.36969488859176636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.006480692885816097</internalNodes>
          <leafValues>0.18342889845371246 -0.10369956493377686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 -0.006026097573339939</internalNodes>
          <leafValues>0.16697601974010468 -0.11463713645935059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.0028806361369788647</internalNodes>
          <leafValues>-0.11206885427236557 0.17275096476078033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.01469096913933754</internalNodes>
          <leafValues>-0.8373711705207825 0.023213762789964676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.00043391119106672704</internalNodes>
          <leafValues>0.14828990399837494 -0.12380596995353699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 -0.1727927178144455</internalNodes>
          <leafValues>-0.8017246127128601 0.02518853358924389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.025680772960186005</internalNodes>
          <leafValues>0.2527691423892975 -0.07844551652669907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 -0.13529063761234283</internalNodes>
          <leafValues>-0.6610561609268188 0.03141118213534355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.020098581910133362</internalNodes>
          <leafValues>-0.07986349612474442 0.2916097939014435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.0017378174234181643</internalNodes>
          <leafValues>0.07818633317947388 -0.2556018531322479</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.060041069984436</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 60 -0.0089851263910532</internalNodes>
          <leafValues>-0.39296823740005493 0.10362235456705093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.006716549396514893</internalNodes>
          <leafValues>0.08439735323190689 -0.37362033128738403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 -0.034729667007923126</internalNodes>
          <leafValues>0.1993991732597351 -0.15634457767009735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 0.008129250258207321</internalNodes>
          <leafValues>-0.0784619078040123 0.36381787061691284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.032082803547382355</internalNodes>
          <leafValues>-0.06413208693265915 0.44602692127227783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.001263681915588677</internalNodes>
          <leafValues>0.056691959500312805 -0.4506317675113678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.029358964413404465</internalNodes>
          <leafValues>0.2844086289405823 -0.08952982723712921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.012296434491872787</internalNodes>
          <leafValues>0.10315462946891785 -0.25436365604400635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 -0.02916821464896202</internalNodes>
          <leafValues>0.20132994651794434 -0.13800156116485596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.003452049568295479</internalNodes>
          <leafValues>0.24099792540073395 -0.09597833454608917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0010709520429372787</internalNodes>
          <leafValues>-0.4882785975933075 0.04566364735364914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.011611256748437881</internalNodes>
          <leafValues>0.05833899602293968 -0.36090636253356934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.04245305806398392</internalNodes>
          <leafValues>-0.5504831075668335 0.0411277674138546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -4.3998094042763114e-05</internalNodes>
          <leafValues>0.1636819690465927 -0.1348990648984909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 -0.07780466228723526</internalNodes>
          <leafValues>-0.5777279138565063 0.03996603190898895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.0009232464362867177</internalNodes>
          <leafValues>0.17463329434394836 -0.13323527574539185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.007405141368508339</internalNodes>
          <leafValues>0.224959135055542 -0.10274861752986908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.004807820077985525</internalNodes>
          <leafValues>0.2922031581401825 -0.07404116541147232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 -0.05065008997917175</internalNodes>
          <leafValues>-0.6409311294555664 0.03551902994513512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.001316277077421546</internalNodes>
          <leafValues>0.19500300288200378 -0.11140740662813187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.01553340069949627</internalNodes>
          <leafValues>0.032076768577098846 -0.6570046544075012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.00020693532133009285</internalNodes>
          <leafValues>0.15001468360424042 -0.13592207431793213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.03108147904276848</internalNodes>
          <leafValues>0.3677506148815155 -0.057071834802627563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 0.005036699585616589</internalNodes>
          <leafValues>0.06212575361132622 -0.342410147190094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.00044313404941931367</internalNodes>
          <leafValues>-0.15666772425174713 0.14105473458766937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 0.002509777434170246</internalNodes>
          <leafValues>-0.07830654829740524 0.2504275143146515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.0027703149244189262</internalNodes>
          <leafValues>0.2188492715358734 -0.09676215797662735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.03840726241469383</internalNodes>
          <leafValues>0.03495311737060547 -0.5892007350921631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.02872445434331894</internalNodes>
          <leafValues>0.034259896725416183 -0.5348337888717651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.6400326490402222</internalNodes>
          <leafValues>-0.5615322589874268 0.0321277491748333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -4.3137646571267396e-05</internalNodes>
          <leafValues>0.134652778506279 -0.1506904512643814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.00744975358247757</internalNodes>
          <leafValues>0.18088434636592865 -0.11736884713172913</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.0019328310154378414</internalNodes>
          <leafValues>0.24163074791431427 -0.08167937397956848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0002103510487359017</internalNodes>
          <leafValues>-0.1232486218214035 0.16384263336658478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.00046245899284258485</internalNodes>
          <leafValues>0.04466653987765312 -0.43955105543136597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 0.11858925223350525</internalNodes>
          <leafValues>0.02678557112812996 -0.6642347574234009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 0.05643848329782486</internalNodes>
          <leafValues>-0.06877211481332779 0.3022334575653076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 -0.1274440586566925</internalNodes>
          <leafValues>-0.6400030851364136 0.03029271587729454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.017181646078824997</internalNodes>
          <leafValues>0.3943226635456085 -0.051149606704711914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.30901962518692017</internalNodes>
          <leafValues>0.438010573387146 -0.045466791838407516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 -0.011173120699822903</internalNodes>
          <leafValues>0.16089306771755219 -0.1400291472673416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 -0.009088372811675072</internalNodes>
          <leafValues>-0.3748319745063782 0.05313938483595848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.003820725018158555</internalNodes>
          <leafValues>0.03716854751110077 -0.49470090866088867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -8.93492906470783e-05</internalNodes>
          <leafValues>0.12587159872055054 -0.1474831998348236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.004267110489308834</internalNodes>
          <leafValues>0.023488273844122887 -0.8307217359542847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 -0.039389483630657196</internalNodes>
          <leafValues>0.23167312145233154 -0.08105897903442383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.004234826657921076</internalNodes>
          <leafValues>0.13744400441646576 -0.14399562776088715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.0019218814559280872</internalNodes>
          <leafValues>0.17917631566524506 -0.11045590788125992</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1052395105361938</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 187 -0.002318054437637329</internalNodes>
          <leafValues>-0.7832517623901367 0.056846484541893005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0020638061687350273</internalNodes>
          <leafValues>-0.5272415280342102 0.04888943210244179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.04292456805706024</internalNodes>
          <leafValues>-0.0707818865776062 0.4524294137954712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 0.04931008443236351</internalNodes>
          <leafValues>-0.054157622158527374 0.5122565627098083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.019512217491865158</internalNodes>
          <leafValues>0.06776805967092514 -0.40573233366012573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.000989559106528759</internalNodes>
          <leafValues>0.1881018728017807 -0.15100020170211792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0005303409416228533</internalNodes>
          <leafValues>-0.40141862630844116 0.06909887492656708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.00368313817307353</internalNodes>
          <leafValues>0.16718274354934692 -0.16310907900333405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 -0.01930426061153412</internalNodes>
          <leafValues>0.2926095426082611 -0.08844127506017685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0009403363801538944</internalNodes>
          <leafValues>0.0584104023873806 -0.44925811886787415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0008991817012429237</internalNodes>
          <leafValues>0.15461504459381104 -0.1686595380306244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.004507030360400677</internalNodes>
          <leafValues>-0.1318606585264206 0.1880730390548706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 -0.0198955237865448</internalNodes>
          <leafValues>0.3143916428089142 -0.07179737091064453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.0007460352499037981</internalNodes>
          <leafValues>0.03261055424809456 -0.6924332976341248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.01314073707908392</internalNodes>
          <leafValues>0.28094154596328735 -0.08260846138000488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.009872578084468842</internalNodes>
          <leafValues>0.20539222657680511 -0.12273919582366943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.010041913017630577</internalNodes>
          <leafValues>-0.1286885142326355 0.2004559338092804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.003042618976905942</internalNodes>
          <leafValues>0.061430882662534714 -0.38395956158638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.03330568969249725</internalNodes>
          <leafValues>0.3017800450325012 -0.08284102380275726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.02873418480157852</internalNodes>
          <leafValues>0.39870497584342957 -0.06537193804979324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.08274027705192566</internalNodes>
          <leafValues>-0.6227841973304749 0.05078451335430145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0005773331504315138</internalNodes>
          <leafValues>-0.2669419050216675 0.06843777745962143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.002382535021752119</internalNodes>
          <leafValues>0.17269667983055115 -0.11453782767057419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.009814301505684853</internalNodes>
          <leafValues>0.18600745499134064 -0.11033441871404648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.003064352786168456</internalNodes>
          <leafValues>0.13833846151828766 -0.15555256605148315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.004581036977469921</internalNodes>
          <leafValues>0.18834981322288513 -0.12270643562078476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.07383304834365845</internalNodes>
          <leafValues>-0.5165022611618042 0.0441814623773098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.00029477057978510857</internalNodes>
          <leafValues>-0.3694581091403961 0.05274367332458496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.14171096682548523</internalNodes>
          <leafValues>-0.049500226974487305 0.3988790214061737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.001715627033263445</internalNodes>
          <leafValues>0.15656092762947083 -0.1209099218249321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.005362588446587324</internalNodes>
          <leafValues>0.2577447295188904 -0.07418636232614517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.006189330015331507</internalNodes>
          <leafValues>0.19606322050094604 -0.11512882262468338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.025217846035957336</internalNodes>
          <leafValues>0.04369444027543068 -0.5007317662239075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.0015835401136428118</internalNodes>
          <leafValues>-0.08828844875097275 0.22489561140537262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.0005545950261875987</internalNodes>
          <leafValues>-0.09275618940591812 0.2066967487335205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0005651930696330965</internalNodes>
          <leafValues>-0.667758047580719 0.03008803352713585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 -0.004895079880952835</internalNodes>
          <leafValues>0.15639252960681915 -0.12597937881946564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.044279396533966064</internalNodes>
          <leafValues>-0.5277561545372009 0.03904927521944046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.016439834609627724</internalNodes>
          <leafValues>-0.7642664909362793 0.020638111978769302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.10458247363567352</internalNodes>
          <leafValues>0.020253067836165428 -0.7560065984725952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 0.010809877887368202</internalNodes>
          <leafValues>-0.0874667763710022 0.23443834483623505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 0.007993649691343307</internalNodes>
          <leafValues>-0.04457126557826996 0.4385969936847687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 2.01521506824065e-05</internalNodes>
          <leafValues>-0.13263612985610962 0.13625802099704742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.0005188599461689591</internalNodes>
          <leafValues>0.19063466787338257 -0.09512283653020859</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.004741682671010494</internalNodes>
          <leafValues>0.1703784465789795 -0.10606816411018372</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.019178010523319244</internalNodes>
          <leafValues>0.19975236058235168 -0.09349638968706131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.0011816706974059343</internalNodes>
          <leafValues>0.13739143311977386 -0.14076274633407593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.025610780343413353</internalNodes>
          <leafValues>0.026881862431764603 -0.6951205730438232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.001261525321751833</internalNodes>
          <leafValues>-0.5466670393943787 0.026716209948062897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 2.1211042621871457e-05</internalNodes>
          <leafValues>-0.15380918979644775 0.11401946097612381</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3621879816055298</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 443 0.004527639131993055</internalNodes>
          <leafValues>-0.15104730427265167 0.23102682828903198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.004807143472135067</internalNodes>
          <leafValues>0.19028082489967346 -0.17329350113868713</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.004507030360400677</internalNodes>
          <leafValues>-0.1458616554737091 0.20957957208156586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.0004945621476508677</internalNodes>
          <leafValues>0.06919117271900177 -0.3889726996421814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.004291611723601818</internalNodes>
          <leafValues>-0.12003899365663528 0.21984747052192688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.03239884227514267</internalNodes>
          <leafValues>0.3606121838092804 -0.07078449428081512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.01904647797346115</internalNodes>
          <leafValues>-0.08784177899360657 0.2803530693054199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.0050421468913555145</internalNodes>
          <leafValues>0.07835474610328674 -0.3356032967567444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.02936728671193123</internalNodes>
          <leafValues>-0.07714317739009857 0.32331591844558716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.03677435219287872</internalNodes>
          <leafValues>-0.05372219532728195 0.4692251682281494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.004118192009627819</internalNodes>
          <leafValues>0.07776308059692383 -0.35604602098464966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.003913438878953457</internalNodes>
          <leafValues>-0.09492233395576477 0.24485662579536438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0014521304983645678</internalNodes>
          <leafValues>0.03632225841283798 -0.6141324639320374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.002257373183965683</internalNodes>
          <leafValues>-0.6992887854576111 0.028062723577022552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.0014200655277818441</internalNodes>
          <leafValues>0.205213725566864 -0.11372091621160507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.02109229937195778</internalNodes>
          <leafValues>0.23656870424747467 -0.08799953758716583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 -0.017118403688073158</internalNodes>
          <leafValues>0.2500916123390198 -0.0871368795633316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.034683480858802795</internalNodes>
          <leafValues>0.3702753484249115 -0.05693705379962921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.02010570839047432</internalNodes>
          <leafValues>-0.4076714515686035 0.057437390089035034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.11750651895999908</internalNodes>
          <leafValues>0.07025065273046494 -0.3381158113479614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.009936929680407047</internalNodes>
          <leafValues>-0.09801141172647476 0.26234349608421326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.02255849353969097</internalNodes>
          <leafValues>-0.06633191555738449 0.3782278597354889</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.022884337231516838</internalNodes>
          <leafValues>0.0551820769906044 -0.43526604771614075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.0008841484086588025</internalNodes>
          <leafValues>0.16643545031547546 -0.11738251894712448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 -0.00447476003319025</internalNodes>
          <leafValues>0.14122149348258972 -0.1413906067609787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.01721203327178955</internalNodes>
          <leafValues>0.05153471231460571 -0.39321646094322205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.06464068591594696</internalNodes>
          <leafValues>0.03186117857694626 -0.6295376420021057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.01387067325413227</internalNodes>
          <leafValues>-0.041597768664360046 0.5696533918380737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.040475450456142426</internalNodes>
          <leafValues>0.3962768018245697 -0.04738140106201172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 2.174948349420447e-05</internalNodes>
          <leafValues>-0.16181914508342743 0.1310548633337021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.00425355788320303</internalNodes>
          <leafValues>0.1778232455253601 -0.125026136636734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.041292957961559296</internalNodes>
          <leafValues>-0.031275514513254166 0.6454121470451355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.12318405508995056</internalNodes>
          <leafValues>-0.6674211025238037 0.03184441477060318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 0.016343817114830017</internalNodes>
          <leafValues>-0.09469485282897949 0.19520552456378937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 5.540511483559385e-05</internalNodes>
          <leafValues>-0.19149410724639893 0.09877884387969971</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.03180277720093727</internalNodes>
          <leafValues>0.03128533065319061 -0.5809653401374817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.000626245338935405</internalNodes>
          <leafValues>0.15004830062389374 -0.12068500369787216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.00729644950479269</internalNodes>
          <leafValues>-0.38468995690345764 0.05009206384420395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.008161064237356186</internalNodes>
          <leafValues>-0.05422605201601982 0.3548583984375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0002896875375881791</internalNodes>
          <leafValues>-0.11901497095823288 0.15845300257205963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.00838351808488369</internalNodes>
          <leafValues>-0.3721587359905243 0.053028520196676254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 -0.0054790545254945755</internalNodes>
          <leafValues>0.1283871829509735 -0.14655324816703796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.0048371730372309685</internalNodes>
          <leafValues>-0.4974619746208191 0.03589826077222824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.03879139572381973</internalNodes>
          <leafValues>0.29850563406944275 -0.0589442178606987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.10793577134609222</internalNodes>
          <leafValues>-0.8086897134780884 0.022056398913264275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.00041852533468045294</internalNodes>
          <leafValues>-0.10796225816011429 0.1574787199497223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.002583319554105401</internalNodes>
          <leafValues>0.03341933712363243 -0.5123910903930664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.014521325007081032</internalNodes>
          <leafValues>-0.24705229699611664 0.06856010854244232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 -0.001970222219824791</internalNodes>
          <leafValues>0.19808204472064972 -0.08620834350585938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -2.6715873900684528e-05</internalNodes>
          <leafValues>0.1097378060221672 -0.15720681846141815</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.206203579902649</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 455 0.01090295985341072</internalNodes>
          <leafValues>-0.1252966672182083 0.29942482709884644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.029550772160291672</internalNodes>
          <leafValues>0.4482865333557129 -0.07350502908229828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.04342218115925789</internalNodes>
          <leafValues>-0.7653102874755859 0.038658998906612396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.0074880700558424</internalNodes>
          <leafValues>0.1857278198003769 -0.1386176347732544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.06762422621250153</internalNodes>
          <leafValues>-0.04802737757563591 0.5780657529830933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.014421219006180763</internalNodes>
          <leafValues>0.2881561517715454 -0.09259507060050964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.005051702260971069</internalNodes>
          <leafValues>0.17603197693824768 -0.15081003308296204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.005370631348341703</internalNodes>
          <leafValues>-0.1329207420349121 0.19999900460243225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.025153102353215218</internalNodes>
          <leafValues>0.2893732488155365 -0.08185731619596481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.010108580812811852</internalNodes>
          <leafValues>0.04490901157259941 -0.5294057130813599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.014039904810488224</internalNodes>
          <leafValues>-0.09760449826717377 0.2528863847255707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.0022137381602078676</internalNodes>
          <leafValues>0.07726180553436279 -0.27234014868736267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 9.752668120199814e-05</internalNodes>
          <leafValues>-0.16889449954032898 0.13591629266738892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.003782218787819147</internalNodes>
          <leafValues>0.24924331903457642 -0.08342056721448898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.00028042064514011145</internalNodes>
          <leafValues>0.09304751455783844 -0.22325529158115387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.009457919746637344</internalNodes>
          <leafValues>0.21048668026924133 -0.11028464883565903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.009174522012472153</internalNodes>
          <leafValues>0.20760822296142578 -0.10811320692300797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.005581161472946405</internalNodes>
          <leafValues>0.13986413180828094 -0.16104890406131744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.007554220035672188</internalNodes>
          <leafValues>0.18987149000167847 -0.10886187106370926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 -0.02034735679626465</internalNodes>
          <leafValues>0.38966047763824463 -0.05391567200422287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.002193289343267679</internalNodes>
          <leafValues>0.053191181272268295 -0.39083316922187805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.002973793772980571</internalNodes>
          <leafValues>0.23760512471199036 -0.0906926840543747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.0028917326126247644</internalNodes>
          <leafValues>0.053274355828762054 -0.42895299196243286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.0018920175498351455</internalNodes>
          <leafValues>0.243277907371521 -0.08520853519439697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.028949029743671417</internalNodes>
          <leafValues>0.37126052379608154 -0.055771708488464355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 -0.005850327201187611</internalNodes>
          <leafValues>0.18238884210586548 -0.11247430741786957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.10805590450763702</internalNodes>
          <leafValues>0.04217704385519028 -0.5353731513023376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 -0.05623597279191017</internalNodes>
          <leafValues>-0.5749537944793701 0.027447273954749107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.03905980661511421</internalNodes>
          <leafValues>0.03153684735298157 -0.5222607851028442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.01729409769177437</internalNodes>
          <leafValues>-0.037556495517492294 0.6172142624855042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 0.00011222310422454029</internalNodes>
          <leafValues>-0.12461172044277191 0.1620613932609558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00039276399184018373</internalNodes>
          <leafValues>0.07122983038425446 -0.2786325216293335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.006751534529030323</internalNodes>
          <leafValues>0.20408250391483307 -0.09655251353979111</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.026606960222125053</internalNodes>
          <leafValues>0.5551213026046753 -0.03375989571213722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.0016831590328365564</internalNodes>
          <leafValues>0.16453558206558228 -0.11525676399469376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.0036916439421474934</internalNodes>
          <leafValues>0.05013345927000046 -0.394178569316864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 -0.0018853710498660803</internalNodes>
          <leafValues>0.2141912281513214 -0.09793052077293396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.10788117349147797</internalNodes>
          <leafValues>-0.6607289910316467 0.03119201399385929</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.026916444301605225</internalNodes>
          <leafValues>-0.34472066164016724 0.05624576658010483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.00629737414419651</internalNodes>
          <leafValues>0.031178852543234825 -0.48493173718452454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.003907892387360334</internalNodes>
          <leafValues>0.15508711338043213 -0.10840065032243729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 0.02439773455262184</internalNodes>
          <leafValues>-0.06987355649471283 0.2439415603876114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0011200044536963105</internalNodes>
          <leafValues>-0.6024506092071533 0.029833201318979263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.017807452008128166</internalNodes>
          <leafValues>0.34085020422935486 -0.05183449760079384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.05027838796377182</internalNodes>
          <leafValues>-0.7822755575180054 0.02279515191912651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.003602206241339445</internalNodes>
          <leafValues>0.039797618985176086 -0.3611070513725281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.11309872567653656</internalNodes>
          <leafValues>-0.05318117514252663 0.3757571280002594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.014508413150906563</internalNodes>
          <leafValues>0.0490933321416378 -0.46314090490341187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.03769080713391304</internalNodes>
          <leafValues>-0.03685038536787033 0.5029784440994263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 -0.004373521544039249</internalNodes>
          <leafValues>0.14511798322200775 -0.11803698539733887</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2929309606552124</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 232 -0.002574633341282606</internalNodes>
          <leafValues>0.17521725594997406 -0.19971546530723572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.04188273102045059</internalNodes>
          <leafValues>0.36789801716804504 -0.07817283272743225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.03254266083240509</internalNodes>
          <leafValues>-0.06409820169210434 0.40667322278022766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.011236993595957756</internalNodes>
          <leafValues>-0.12766970694065094 0.2199658304452896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.035326071083545685</internalNodes>
          <leafValues>-0.06027038395404816 0.44367820024490356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.009386105462908745</internalNodes>
          <leafValues>0.08789733052253723 -0.29551607370376587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0010816357098519802</internalNodes>
          <leafValues>0.19901062548160553 -0.11416091024875641</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.008516371250152588</internalNodes>
          <leafValues>-0.5105536580085754 0.04211399704217911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 0.028775112703442574</internalNodes>
          <leafValues>-0.04164671525359154 0.5112956166267395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 0.0013465045485645533</internalNodes>
          <leafValues>-0.09066098928451538 0.22403648495674133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.006441602483391762</internalNodes>
          <leafValues>0.17147433757781982 -0.11104468256235123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0005685273790732026</internalNodes>
          <leafValues>-0.17895358800888062 0.11193341761827469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.005564497318118811</internalNodes>
          <leafValues>0.05147627741098404 -0.362872451543808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.0371837355196476</internalNodes>
          <leafValues>0.3269604742527008 -0.05647717043757439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.03245270624756813</internalNodes>
          <leafValues>-0.0683319941163063 0.31561359763145447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.010077061131596565</internalNodes>
          <leafValues>0.022351160645484924 -0.8648853898048401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.002382906386628747</internalNodes>
          <leafValues>0.18191476166248322 -0.10373710840940475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.0017991723725572228</internalNodes>
          <leafValues>0.17254863679409027 -0.11353134363889694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.02618025615811348</internalNodes>
          <leafValues>0.26490893959999084 -0.06402468681335449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 0.0018528501968830824</internalNodes>
          <leafValues>0.06918235868215561 -0.2641904950141907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 0.00015934044495224953</internalNodes>
          <leafValues>-0.12216056138277054 0.1433880478143692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 -0.012592580169439316</internalNodes>
          <leafValues>0.23153698444366455 -0.07155781984329224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.008069626055657864</internalNodes>
          <leafValues>-0.09556780010461807 0.19616639614105225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.008249489590525627</internalNodes>
          <leafValues>0.04305756092071533 -0.41389694809913635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.0009307693690061569</internalNodes>
          <leafValues>0.1734379529953003 -0.10103689134120941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.015467831864953041</internalNodes>
          <leafValues>-0.07298112660646439 0.2677617371082306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.0036302576772868633</internalNodes>
          <leafValues>0.17621099948883057 -0.10083466023206711</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.003520339261740446</internalNodes>
          <leafValues>0.09001733362674713 -0.21944329142570496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.4236220121383667</internalNodes>
          <leafValues>0.5899956226348877 -0.038619596511125565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.0030443379655480385</internalNodes>
          <leafValues>0.24160441756248474 -0.071180559694767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.09063450992107391</internalNodes>
          <leafValues>0.030072299763560295 -0.6061522960662842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.020630603656172752</internalNodes>
          <leafValues>-0.257734090089798 0.06394151598215103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.0590352863073349</internalNodes>
          <leafValues>-0.8151989579200745 0.019119033589959145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 -0.008792196400463581</internalNodes>
          <leafValues>0.22179028391838074 -0.0737825408577919</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.007203570567071438</internalNodes>
          <leafValues>0.16451646387577057 -0.10267405211925507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.009198474697768688</internalNodes>
          <leafValues>0.151340052485466 -0.11479659378528595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 -0.008936747908592224</internalNodes>
          <leafValues>0.24159805476665497 -0.08210570365190506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.0013116160407662392</internalNodes>
          <leafValues>-0.4979495406150818 0.03709385171532631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.02433152124285698</internalNodes>
          <leafValues>0.05231408402323723 -0.32285603880882263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 4.171877299086191e-05</internalNodes>
          <leafValues>-0.16036204993724823 0.11472634226083755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.005482700187712908</internalNodes>
          <leafValues>0.1882808655500412 -0.09281204640865326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 0.0030552567914128304</internalNodes>
          <leafValues>-0.10383552312850952 0.16936995089054108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.0006918443250469863</internalNodes>
          <leafValues>0.15439556539058685 -0.10542429983615875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.011238286271691322</internalNodes>
          <leafValues>0.22525648772716522 -0.07248465716838837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0005648540100082755</internalNodes>
          <leafValues>-0.35749486088752747 0.04792296141386032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.0009224643581546843</internalNodes>
          <leafValues>0.1482664942741394 -0.12171205133199692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.31346946954727173</internalNodes>
          <leafValues>-0.020834004506468773 0.7763895392417908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.00804612971842289</internalNodes>
          <leafValues>0.17373134195804596 -0.08910521119832993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 -0.05172085762023926</internalNodes>
          <leafValues>-0.6819313764572144 0.02327357605099678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 0.026226041838526726</internalNodes>
          <leafValues>0.028569472953677177 -0.5146403908729553</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.181126356124878</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 246 -0.005951334722340107</internalNodes>
          <leafValues>0.15809579193592072 -0.17036113142967224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.006113745272159576</internalNodes>
          <leafValues>0.18198703229427338 -0.14039872586727142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.020247014239430428</internalNodes>
          <leafValues>-0.08839163929224014 0.2779657244682312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.004214441403746605</internalNodes>
          <leafValues>-0.08400066196918488 0.29379165172576904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.004056143574416637</internalNodes>
          <leafValues>-0.30926764011383057 0.08197245746850967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.004869399592280388</internalNodes>
          <leafValues>0.07195967435836792 -0.3900178372859955</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.003801425453275442</internalNodes>
          <leafValues>-0.07601938396692276 0.3443586528301239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.024156194180250168</internalNodes>
          <leafValues>-0.38418129086494446 0.06439486145973206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 0.006599102169275284</internalNodes>
          <leafValues>-0.09519641101360321 0.23397009074687958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 0.0022048817481845617</internalNodes>
          <leafValues>-0.07302062958478928 0.29286789894104004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.030688056722283363</internalNodes>
          <leafValues>0.31756991147994995 -0.06584296375513077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.001454588957130909</internalNodes>
          <leafValues>0.19642511010169983 -0.1088482141494751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.0239342600107193</internalNodes>
          <leafValues>-0.06093433499336243 0.35023894906044006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.00016422582848463207</internalNodes>
          <leafValues>0.08467768132686615 -0.25106245279312134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.020382776856422424</internalNodes>
          <leafValues>0.24936054646968842 -0.08516859263181686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.008403673768043518</internalNodes>
          <leafValues>0.038201142102479935 -0.5487310290336609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.01245907973498106</internalNodes>
          <leafValues>0.17849604785442352 -0.1100315973162651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.0826454907655716</internalNodes>
          <leafValues>-0.7078831195831299 0.0290340818464756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.0004010335833299905</internalNodes>
          <leafValues>-0.11965286731719971 0.15965235233306885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0005897767841815948</internalNodes>
          <leafValues>-0.1769701987504959 0.10625190287828445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.072498619556427</internalNodes>
          <leafValues>-0.7067030668258667 0.02765095792710781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 -0.03975919634103775</internalNodes>
          <leafValues>0.2525390088558197 -0.08345995098352432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.008091401308774948</internalNodes>
          <leafValues>0.1514090597629547 -0.12632422149181366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.000427707884227857</internalNodes>
          <leafValues>0.03727709874510765 -0.5399420261383057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.008518360555171967</internalNodes>
          <leafValues>-0.04816846549510956 0.4400465190410614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.00410942267626524</internalNodes>
          <leafValues>0.16107279062271118 -0.12037910521030426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 0.007652877829968929</internalNodes>
          <leafValues>0.046253375709056854 -0.4142237901687622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.006342379841953516</internalNodes>
          <leafValues>0.1550540179014206 -0.12259849905967712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 -0.0015830971533432603</internalNodes>
          <leafValues>0.22366021573543549 -0.08269023895263672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.0015615395968779922</internalNodes>
          <leafValues>-0.09609720855951309 0.22679929435253143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.015003148466348648</internalNodes>
          <leafValues>0.33022773265838623 -0.05487094819545746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 0.03911104053258896</internalNodes>
          <leafValues>0.031714215874671936 -0.6176642179489136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.0182675588876009</internalNodes>
          <leafValues>-0.3988504111766815 0.042828455567359924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 -0.0012515229173004627</internalNodes>
          <leafValues>0.2067146599292755 -0.08866287767887115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 -0.1958428919315338</internalNodes>
          <leafValues>-0.8219022154808044 0.02179892361164093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.0001285987818846479</internalNodes>
          <leafValues>0.09940885752439499 -0.16883990168571472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 0.03157432749867439</internalNodes>
          <leafValues>-0.03647531569004059 0.4909379482269287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.0006001015426591039</internalNodes>
          <leafValues>0.1820814609527588 -0.09420476853847504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.025926372036337852</internalNodes>
          <leafValues>-0.6159707307815552 0.02649916149675846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0006586296949535608</internalNodes>
          <leafValues>-0.4360642731189728 0.03478577360510826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0006792307831346989</internalNodes>
          <leafValues>0.07198721915483475 -0.23487751185894012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.002999854739755392</internalNodes>
          <leafValues>-0.07391822338104248 0.23018458485603333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.0013705763267353177</internalNodes>
          <leafValues>0.17081575095653534 -0.1110369861125946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.03500859811902046</internalNodes>
          <leafValues>-0.8298832774162292 0.02312106266617775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.03475712984800339</internalNodes>
          <leafValues>0.29188862442970276 -0.06464660912752151</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.006816331762820482</internalNodes>
          <leafValues>-0.09355401247739792 0.23972582817077637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.0011183475144207478</internalNodes>
          <leafValues>-0.08543889224529266 0.20130202174186707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.0030190132092684507</internalNodes>
          <leafValues>0.15222156047821045 -0.12674947082996368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 -0.00034749414771795273</internalNodes>
          <leafValues>0.19236770272254944 -0.08381152898073196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.0007909135310910642</internalNodes>
          <leafValues>0.20146767795085907 -0.08943883329629898</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.364696979522705</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 156 0.009673228487372398</internalNodes>
          <leafValues>-0.14526352286338806 0.2509056031703949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.040414534509181976</internalNodes>
          <leafValues>-0.09061498939990997 0.3606109321117401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.023001620545983315</internalNodes>
          <leafValues>-0.07888314127922058 0.3626438081264496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.04132014513015747</internalNodes>
          <leafValues>-0.046543750911951065 0.456830769777298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.0345606729388237</internalNodes>
          <leafValues>-0.052240293473005295 0.421714723110199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.00837724283337593</internalNodes>
          <leafValues>0.08719993382692337 -0.29406869411468506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.007370499894022942</internalNodes>
          <leafValues>0.29763028025627136 -0.08443861454725266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.01366059947758913</internalNodes>
          <leafValues>0.22343572974205017 -0.09234412759542465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.007754083722829819</internalNodes>
          <leafValues>0.18003463745117188 -0.11741527915000916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0009090210660360754</internalNodes>
          <leafValues>-0.46609213948249817 0.04447070509195328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 -0.007052022498100996</internalNodes>
          <leafValues>0.18598683178424835 -0.11042239516973495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.02395050600171089</internalNodes>
          <leafValues>0.06447187066078186 -0.33123359084129333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.0019059933256357908</internalNodes>
          <leafValues>-0.16530552506446838 0.1463068574666977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 -0.0258965864777565</internalNodes>
          <leafValues>0.2529169023036957 -0.07695014029741287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.008572356775403023</internalNodes>
          <leafValues>0.20301511883735657 -0.09849891811609268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.011400880292057991</internalNodes>
          <leafValues>-0.5884984731674194 0.03098549321293831</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.01500527560710907</internalNodes>
          <leafValues>0.030238691717386246 -0.5300383567810059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.015223119407892227</internalNodes>
          <leafValues>0.2644985616207123 -0.07025732100009918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.008503204211592674</internalNodes>
          <leafValues>-0.09789000451564789 0.20614275336265564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.17722086608409882</internalNodes>
          <leafValues>-0.3567539155483246 0.05399690940976143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.001807451480999589</internalNodes>
          <leafValues>0.21593494713306427 -0.0932452529668808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 0.01884792558848858</internalNodes>
          <leafValues>-0.059952810406684875 0.2781437039375305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 0.026803091168403625</internalNodes>
          <leafValues>-0.03746504336595535 0.46273288130760193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.0243942029774189</internalNodes>
          <leafValues>0.2933664321899414 -0.05727299675345421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.012101443484425545</internalNodes>
          <leafValues>0.16866831481456757 -0.10279611498117447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.0005928471218794584</internalNodes>
          <leafValues>0.1543273776769638 -0.11730657517910004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0037490897811949253</internalNodes>
          <leafValues>0.06317324191331863 -0.29086384177207947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.011555851437151432</internalNodes>
          <leafValues>0.19563807547092438 -0.09637990593910217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 -0.010708434507250786</internalNodes>
          <leafValues>0.18041442334651947 -0.09863448143005371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 0.001635042135603726</internalNodes>
          <leafValues>-0.11253510415554047 0.16039791703224182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0002687230589799583</internalNodes>
          <leafValues>0.0493321567773819 -0.35770383477211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 -0.014764826744794846</internalNodes>
          <leafValues>0.24298004806041718 -0.0755351260304451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.046819474548101425</internalNodes>
          <leafValues>-0.725514829158783 0.024552851915359497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 0.0006954161217436194</internalNodes>
          <leafValues>-0.1060621440410614 0.16139884293079376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -8.174606045940891e-05</internalNodes>
          <leafValues>0.15106822550296783 -0.10808181017637253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 5.482862616190687e-05</internalNodes>
          <leafValues>-0.1291244477033615 0.12160337716341019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.01334996148943901</internalNodes>
          <leafValues>-0.6437154412269592 0.025344550609588623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.011602157726883888</internalNodes>
          <leafValues>-0.05356944724917412 0.3237755596637726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.0018084323965013027</internalNodes>
          <leafValues>0.14952343702316284 -0.14964012801647186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0006886929622851312</internalNodes>
          <leafValues>-0.27059122920036316 0.06100502610206604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.15966400504112244</internalNodes>
          <leafValues>-0.5134405493736267 0.03011924773454666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.12202467024326324</internalNodes>
          <leafValues>-0.8914152979850769 0.015165401622653008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.010882500559091568</internalNodes>
          <leafValues>0.16115953028202057 -0.10114046186208725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.21565189957618713</internalNodes>
          <leafValues>0.6775896549224854 -0.02515455335378647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 0.12808293104171753</internalNodes>
          <leafValues>0.025778694078326225 -0.7730391025543213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.011581407859921455</internalNodes>
          <leafValues>-0.4983443319797516 0.026212770491838455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -2.496725028322544e-05</internalNodes>
          <leafValues>0.11458508670330048 -0.13041198253631592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.009575393982231617</internalNodes>
          <leafValues>-0.07448422908782959 0.2079419642686844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.0036078505218029022</internalNodes>
          <leafValues>0.06777959316968918 -0.23403361439704895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.0007602395489811897</internalNodes>
          <leafValues>-0.13791070878505707 0.13327668607234955</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.254786491394043</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 343 -0.009482791647315025</internalNodes>
          <leafValues>0.2295483648777008 -0.140096977353096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.02459483966231346</internalNodes>
          <leafValues>-0.07337912917137146 0.36078089475631714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.010564913973212242</internalNodes>
          <leafValues>0.2923632264137268 -0.0907357856631279</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.018715422600507736</internalNodes>
          <leafValues>0.049868080765008926 -0.48246416449546814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.02421201765537262</internalNodes>
          <leafValues>0.2811689078807831 -0.07887519150972366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.02091885358095169</internalNodes>
          <leafValues>0.20719726383686066 -0.1050993800163269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.009754395112395287</internalNodes>
          <leafValues>0.24898038804531097 -0.08500529825687408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0008006701245903969</internalNodes>
          <leafValues>-0.18441709876060486 0.11510306596755981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 0.01752742938697338</internalNodes>
          <leafValues>-0.07470173388719559 0.27393844723701477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 0.01840515434741974</internalNodes>
          <leafValues>-0.08936509490013123 0.21188007295131683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.0068175578489899635</internalNodes>
          <leafValues>0.5007642507553101 -0.03774046152830124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.005961664952337742</internalNodes>
          <leafValues>-0.41950809955596924 0.04827885329723358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.016710039228200912</internalNodes>
          <leafValues>-0.0738070160150528 0.2578513026237488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -5.7238354202127084e-05</internalNodes>
          <leafValues>0.13307446241378784 -0.1724604219198227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 -0.005877982825040817</internalNodes>
          <leafValues>0.198740154504776 -0.09063628315925598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.04150095582008362</internalNodes>
          <leafValues>0.07058145105838776 -0.2637048065662384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.06567208468914032</internalNodes>
          <leafValues>-0.038274649530649185 0.48401015996932983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.001600462943315506</internalNodes>
          <leafValues>-0.0754009410738945 0.22059935331344604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.01575138419866562</internalNodes>
          <leafValues>0.03490975499153137 -0.5149155855178833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.002914615673944354</internalNodes>
          <leafValues>-0.26951733231544495 0.06173769757151604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.0017597975675016642</internalNodes>
          <leafValues>0.11186328530311584 -0.16124628484249115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.003999728709459305</internalNodes>
          <leafValues>0.05526159331202507 -0.3123260736465454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.02042585425078869</internalNodes>
          <leafValues>-0.5044967532157898 0.029951361939311028</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0001700556167634204</internalNodes>
          <leafValues>0.15487252175807953 -0.10626325756311417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.0012179305776953697</internalNodes>
          <leafValues>-0.09694241732358932 0.15249723196029663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.002738569863140583</internalNodes>
          <leafValues>-0.05361482501029968 0.2895066440105438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.00041540380334481597</internalNodes>
          <leafValues>0.03954451158642769 -0.44255417585372925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 0.0013795462436974049</internalNodes>
          <leafValues>-0.08665291219949722 0.19359494745731354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.009748495183885098</internalNodes>
          <leafValues>-0.08818046748638153 0.20876288414001465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.005028138868510723</internalNodes>
          <leafValues>0.0687941163778305 -0.33050480484962463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.00598392216488719</internalNodes>
          <leafValues>0.19399233162403107 -0.08836039900779724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.000834620906971395</internalNodes>
          <leafValues>0.15201829373836517 -0.11730353534221649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.039016056805849075</internalNodes>
          <leafValues>0.3574196994304657 -0.04674924537539482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.6007740497589111</internalNodes>
          <leafValues>0.8397599458694458 -0.019102217629551888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.003069389145821333</internalNodes>
          <leafValues>0.17261213064193726 -0.0988263338804245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.0769667997956276</internalNodes>
          <leafValues>0.030329324305057526 -0.579556941986084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0072707245126366615</internalNodes>
          <leafValues>-0.10110887140035629 0.19587144255638123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.01248367503285408</internalNodes>
          <leafValues>0.20894619822502136 -0.08432457596063614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.07157227396965027</internalNodes>
          <leafValues>-0.36162811517715454 0.05392714589834213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.00038043639506213367</internalNodes>
          <leafValues>0.13692325353622437 -0.12945228815078735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0016697931569069624</internalNodes>
          <leafValues>0.04095429554581642 -0.4303218424320221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 432 -0.006560088135302067</internalNodes>
          <leafValues>0.35567736625671387 -0.05049077048897743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.028452491387724876</internalNodes>
          <leafValues>-0.03471699729561806 0.47718653082847595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.0011003399267792702</internalNodes>
          <leafValues>-0.28863638639450073 0.05977348983287811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 0.00750206783413887</internalNodes>
          <leafValues>-0.09606911987066269 0.1694677323102951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 -0.012998305261135101</internalNodes>
          <leafValues>0.25851354002952576 -0.05657018721103668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.0033178026787936687</internalNodes>
          <leafValues>0.14090019464492798 -0.10280662029981613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.010607171803712845</internalNodes>
          <leafValues>0.24716992676258087 -0.06989109516143799</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.06145954132080078</internalNodes>
          <leafValues>0.019316324964165688 -0.836224377155304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 0.033578794449567795</internalNodes>
          <leafValues>-0.024899786338210106 0.8087277412414551</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1038562059402466</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 118 0.0377681665122509</internalNodes>
          <leafValues>-0.08974498510360718 0.31815996766090393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.005536440294235945</internalNodes>
          <leafValues>-0.17276301980018616 0.18074993789196014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.00010959114297293127</internalNodes>
          <leafValues>-0.1336688995361328 0.15788356959819794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.0005758819170296192</internalNodes>
          <leafValues>0.05481373518705368 -0.3969058692455292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.0246592964977026</internalNodes>
          <leafValues>0.1800479143857956 -0.11595623940229416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 0.009245013818144798</internalNodes>
          <leafValues>-0.10905613005161285 0.22373950481414795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.06213301420211792</internalNodes>
          <leafValues>-0.04085664451122284 0.4453611969947815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.01263484824448824</internalNodes>
          <leafValues>0.21445319056510925 -0.09603935480117798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 -0.012110219337046146</internalNodes>
          <leafValues>0.23443707823753357 -0.07962528616189957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.055422812700271606</internalNodes>
          <leafValues>-0.044798385351896286 0.4007808566093445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.005486983340233564</internalNodes>
          <leafValues>0.14625433087348938 -0.13486574590206146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0007704658200964332</internalNodes>
          <leafValues>-0.37077414989471436 0.06276436150074005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 0.008619156666100025</internalNodes>
          <leafValues>0.03173759579658508 -0.5241190195083618</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.012136800214648247</internalNodes>
          <leafValues>0.21104860305786133 -0.08633314818143845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.011569496244192123</internalNodes>
          <leafValues>0.19470982253551483 -0.08947522938251495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.020109698176383972</internalNodes>
          <leafValues>0.28919121623039246 -0.059389665722846985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 0.002367927459999919</internalNodes>
          <leafValues>0.034937042742967606 -0.5183988809585571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.010170670226216316</internalNodes>
          <leafValues>-0.08749492466449738 0.20688165724277496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.0007217547972686589</internalNodes>
          <leafValues>0.16960889101028442 -0.11514728516340256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.07403020560741425</internalNodes>
          <leafValues>0.025593217462301254 -0.7286400198936462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.0650266781449318</internalNodes>
          <leafValues>-0.3974597752094269 0.04001818224787712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 0.0019046287052333355</internalNodes>
          <leafValues>-0.11093486100435257 0.16801710426807404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0001569257874507457</internalNodes>
          <leafValues>0.0595223568379879 -0.28598544001579285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.0009295415948145092</internalNodes>
          <leafValues>0.11098795384168625 -0.15261811017990112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.012981491163372993</internalNodes>
          <leafValues>0.24235279858112335 -0.07173731178045273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0008292996790260077</internalNodes>
          <leafValues>0.03876670449972153 -0.4422524869441986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.07179274410009384</internalNodes>
          <leafValues>-0.5487440824508667 0.028839031234383583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0017645753687247634</internalNodes>
          <leafValues>0.1923917979001999 -0.08773445338010788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.028826842084527016</internalNodes>
          <leafValues>-0.6075277924537659 0.032667405903339386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 0.0078107998706400394</internalNodes>
          <leafValues>0.03544926643371582 -0.42431187629699707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 0.0009351891931146383</internalNodes>
          <leafValues>-0.09824121743440628 0.1720701903104782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 -0.0022822567261755466</internalNodes>
          <leafValues>0.1548622101545334 -0.10493025183677673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.03331190347671509</internalNodes>
          <leafValues>0.03253912553191185 -0.49102532863616943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.008391734212636948</internalNodes>
          <leafValues>0.16695383191108704 -0.09203875809907913</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 0.017694052308797836</internalNodes>
          <leafValues>0.05105198174715042 -0.41267314553260803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 0.006372321397066116</internalNodes>
          <leafValues>-0.06447026133537292 0.2920090854167938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.001421558205038309</internalNodes>
          <leafValues>0.12873326241970062 -0.1293124258518219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.10002235323190689</internalNodes>
          <leafValues>-0.7462881803512573 0.023319805040955544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 4.831008845940232e-05</internalNodes>
          <leafValues>-0.16244229674339294 0.10393492132425308</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0005237733712419868</internalNodes>
          <leafValues>-0.36172011494636536 0.04583939537405968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.0030592340044677258</internalNodes>
          <leafValues>0.24060563743114471 -0.06869250535964966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.001605113153345883</internalNodes>
          <leafValues>-0.054233428090810776 0.2937782406806946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.02635917440056801</internalNodes>
          <leafValues>-0.930575430393219 0.018611688166856766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.014062141999602318</internalNodes>
          <leafValues>-0.10343801230192184 0.153622567653656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 8.519929542671889e-05</internalNodes>
          <leafValues>-0.10641162842512131 0.1530054360628128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.004722598008811474</internalNodes>
          <leafValues>0.037920620292425156 -0.42113763093948364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 -0.09190057218074799</internalNodes>
          <leafValues>-0.6751100420951843 0.0206590685993433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.002604628214612603</internalNodes>
          <leafValues>-0.06319309026002884 0.2543751299381256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 -0.0926591008901596</internalNodes>
          <leafValues>-0.6589772701263428 0.02405359223484993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.025845259428024292</internalNodes>
          <leafValues>-0.8016254901885986 0.016245532780885696</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2836629152297974</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 104 0.0018677201587706804</internalNodes>
          <leafValues>-0.2287648320198059 0.17661041021347046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 0.0160367488861084</internalNodes>
          <leafValues>-0.08990002423524857 0.31020504236221313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 0.0027848833706229925</internalNodes>
          <leafValues>-0.13974878191947937 0.16220128536224365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.05099957436323166</internalNodes>
          <leafValues>-0.05683239549398422 0.41141781210899353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.003256167285144329</internalNodes>
          <leafValues>0.19277915358543396 -0.1227426752448082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.002333741867914796</internalNodes>
          <leafValues>0.047047823667526245 -0.44804179668426514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.02901536598801613</internalNodes>
          <leafValues>-0.4689215123653412 0.04064369574189186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.01759934425354004</internalNodes>
          <leafValues>0.2049741894006729 -0.09639424830675125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.05139540880918503</internalNodes>
          <leafValues>-0.06031126528978348 0.35439467430114746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 0.07499931752681732</internalNodes>
          <leafValues>-0.03109907917678356 0.6350147724151611</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.0022278674878180027</internalNodes>
          <leafValues>0.06047980487346649 -0.3646051585674286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.01765516772866249</internalNodes>
          <leafValues>0.3304595351219177 -0.06516940146684647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.012493282556533813</internalNodes>
          <leafValues>0.21069110929965973 -0.10093612223863602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.0030944272875785828</internalNodes>
          <leafValues>0.17846354842185974 -0.12319429963827133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -2.6615702154231258e-05</internalNodes>
          <leafValues>0.1127975657582283 -0.1941835880279541</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.008087612688541412</internalNodes>
          <leafValues>0.17770275473594666 -0.11093661934137344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.0065664248540997505</internalNodes>
          <leafValues>-0.09185269474983215 0.2398572564125061</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.0017979394178837538</internalNodes>
          <leafValues>-0.13212624192237854 0.1366317868232727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.001162971369922161</internalNodes>
          <leafValues>0.15916606783866882 -0.11488723009824753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.00022349803475663066</internalNodes>
          <leafValues>0.057974960654973984 -0.3042813241481781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 0.09883910417556763</internalNodes>
          <leafValues>0.017118019983172417 -0.9247580766677856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -4.9058362492360175e-05</internalNodes>
          <leafValues>0.11687754094600677 -0.143253356218338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 0.027216002345085144</internalNodes>
          <leafValues>-0.041752349585294724 0.41674119234085083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.006517006084322929</internalNodes>
          <leafValues>-0.10185127705335617 0.18157750368118286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.0001729358482407406</internalNodes>
          <leafValues>0.09745963662862778 -0.2268858700990677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 -0.11384707689285278</internalNodes>
          <leafValues>0.7304304838180542 -0.02912970446050167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.03715985268354416</internalNodes>
          <leafValues>-0.043483342975378036 0.38618388772010803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.005563922226428986</internalNodes>
          <leafValues>0.17776741087436676 -0.09733783453702927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.008394483476877213</internalNodes>
          <leafValues>0.1473883092403412 -0.11190032958984375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.0011367890983819962</internalNodes>
          <leafValues>-0.4689997136592865 0.036301176995038986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.002499072114005685</internalNodes>
          <leafValues>0.1856159269809723 -0.0968450978398323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.006598462350666523</internalNodes>
          <leafValues>0.18395952880382538 -0.09588789939880371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0005951049970462918</internalNodes>
          <leafValues>-0.4499374032020569 0.03712652996182442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.036934323608875275</internalNodes>
          <leafValues>0.19908782839775085 -0.08651477098464966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 -0.0011962896678596735</internalNodes>
          <leafValues>0.14175398647785187 -0.1240161880850792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 -0.05194028466939926</internalNodes>
          <leafValues>-0.3333664834499359 0.04915256425738335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.12215454876422882</internalNodes>
          <leafValues>0.3207206726074219 -0.052404433488845825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.0009381987620145082</internalNodes>
          <leafValues>-0.8804027438163757 0.019815776497125626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.001381617272272706</internalNodes>
          <leafValues>0.15539853274822235 -0.10392027348279953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.004192200489342213</internalNodes>
          <leafValues>0.12722234427928925 -0.12051719427108765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.0231788270175457</internalNodes>
          <leafValues>-0.07780949026346207 0.20154531300067902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 -0.0015784509014338255</internalNodes>
          <leafValues>0.12977944314479828 -0.1246262937784195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.004828857723623514</internalNodes>
          <leafValues>0.08935333043336868 -0.16957490146160126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.008435774594545364</internalNodes>
          <leafValues>0.22826457023620605 -0.07564211636781693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.009537789039313793</internalNodes>
          <leafValues>0.0558941550552845 -0.3083536922931671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 -0.02143951505422592</internalNodes>
          <leafValues>0.2974802255630493 -0.06740416586399078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.007712782360613346</internalNodes>
          <leafValues>-0.045101623982191086 0.36426854133605957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.0024841208942234516</internalNodes>
          <leafValues>-0.21357576549053192 0.08404988050460815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.002210816601291299</internalNodes>
          <leafValues>0.1172303631901741 -0.13856865465641022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.003726041177287698</internalNodes>
          <leafValues>0.26279395818710327 -0.0616241991519928</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.245326280593872</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 246 -0.017636675387620926</internalNodes>
          <leafValues>0.26711323857307434 -0.14111073315143585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.006877767853438854</internalNodes>
          <leafValues>0.1842038333415985 -0.1454237848520279</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.0017981261480599642</internalNodes>
          <leafValues>0.21421419084072113 -0.10278850793838501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.023651987314224243</internalNodes>
          <leafValues>-0.026561331003904343 0.8200082778930664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 0.017467964440584183</internalNodes>
          <leafValues>-0.08546410501003265 0.22393034398555756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.012704410590231419</internalNodes>
          <leafValues>-0.6423439383506775 0.029519015923142433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 -0.03930565342307091</internalNodes>
          <leafValues>0.22864118218421936 -0.08334722369909286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.00960899330675602</internalNodes>
          <leafValues>0.042480841279029846 -0.42597901821136475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 0.05131956934928894</internalNodes>
          <leafValues>-0.02794758602976799 0.699785053730011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.0025164284743368626</internalNodes>
          <leafValues>0.06644550710916519 -0.2920473515987396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.004181078635156155</internalNodes>
          <leafValues>0.1644338071346283 -0.11934032291173935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.0019256265368312597</internalNodes>
          <leafValues>0.21843554079532623 -0.0753994733095169</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 -0.25657957792282104</internalNodes>
          <leafValues>-0.9790399074554443 0.017227737233042717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.002829071367159486</internalNodes>
          <leafValues>0.036830246448516846 -0.38031819462776184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.004648012109100819</internalNodes>
          <leafValues>0.12137167155742645 -0.1244269460439682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.024646814912557602</internalNodes>
          <leafValues>0.2560461759567261 -0.06787773966789246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.009664082899689674</internalNodes>
          <leafValues>0.21002539992332458 -0.0867924690246582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.015308194793760777</internalNodes>
          <leafValues>0.2688087821006775 -0.07764173299074173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.0062780980952084064</internalNodes>
          <leafValues>0.15833759307861328 -0.1203332245349884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.00029853818705305457</internalNodes>
          <leafValues>0.041308727115392685 -0.3919958770275116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.0037464553024619818</internalNodes>
          <leafValues>0.15753290057182312 -0.09955967217683792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.07589216530323029</internalNodes>
          <leafValues>-0.05765349045395851 0.3112328052520752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.007715746760368347</internalNodes>
          <leafValues>0.18601907789707184 -0.09604340046644211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.001446353504434228</internalNodes>
          <leafValues>0.1941632479429245 -0.08531863987445831</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.004380803555250168</internalNodes>
          <leafValues>-0.4113059639930725 0.04037439078092575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.020307717844843864</internalNodes>
          <leafValues>0.26507672667503357 -0.06255181133747101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.021876266226172447</internalNodes>
          <leafValues>0.2391413152217865 -0.07165025919675827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.008654669858515263</internalNodes>
          <leafValues>0.03680151328444481 -0.4564758539199829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 -0.00754109863191843</internalNodes>
          <leafValues>0.2371908277273178 -0.07323317229747772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.008375931531190872</internalNodes>
          <leafValues>-0.4385659396648407 0.0432707741856575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 0.0007853044662624598</internalNodes>
          <leafValues>-0.1211097314953804 0.13277524709701538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -7.250798080349341e-05</internalNodes>
          <leafValues>0.14346222579479218 -0.1152268797159195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.000414461363106966</internalNodes>
          <leafValues>0.035550590604543686 -0.43743354082107544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.060468029230833054</internalNodes>
          <leafValues>-0.0581769160926342 0.2552071511745453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 0.029439032077789307</internalNodes>
          <leafValues>-0.03164397552609444 0.4924434423446655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 0.012128807604312897</internalNodes>
          <leafValues>-0.030839448794722557 0.48442575335502625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.001996958162635565</internalNodes>
          <leafValues>0.030352100729942322 -0.5427400469779968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0021228231489658356</internalNodes>
          <leafValues>0.16202287375926971 -0.09715728461742401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.019023114815354347</internalNodes>
          <leafValues>0.2658206820487976 -0.05899111181497574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.002689731540158391</internalNodes>
          <leafValues>-0.0900079607963562 0.1750725358724594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.027303360402584076</internalNodes>
          <leafValues>0.028228411450982094 -0.522396981716156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.005832835100591183</internalNodes>
          <leafValues>0.14295320212841034 -0.10726792365312576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.008061090484261513</internalNodes>
          <leafValues>-0.0767991691827774 0.2405613511800766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0038261604495346546</internalNodes>
          <leafValues>-0.1174851506948471 0.13417217135429382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.01812070608139038</internalNodes>
          <leafValues>-0.2742388844490051 0.05460747703909874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.005344402976334095</internalNodes>
          <leafValues>0.13757432997226715 -0.10651672631502151</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 -0.0149916373193264</internalNodes>
          <leafValues>0.3721046447753906 -0.04073788970708847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.07545216381549835</internalNodes>
          <leafValues>-0.5720439553260803 0.026799965649843216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.13457152247428894</internalNodes>
          <leafValues>0.22946518659591675 -0.06379666924476624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.20088690519332886</internalNodes>
          <leafValues>0.13347908854484558 -0.10477542877197266</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1108262538909912</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 106 0.0034468735102564096</internalNodes>
          <leafValues>-0.22239181399345398 0.166861891746521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.0071685221046209335</internalNodes>
          <leafValues>-0.4663859009742737 0.05286707729101181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.001870406442321837</internalNodes>
          <leafValues>-0.15143832564353943 0.13965655863285065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.00033302890369668603</internalNodes>
          <leafValues>-0.18505018949508667 0.10778284817934036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.004327327013015747</internalNodes>
          <leafValues>0.181272953748703 -0.11289464682340622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.01618500053882599</internalNodes>
          <leafValues>-0.07536011189222336 0.3019348978996277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.007406804710626602</internalNodes>
          <leafValues>0.19504836201667786 -0.10083121061325073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.21252372860908508</internalNodes>
          <leafValues>-0.07332928478717804 0.3052625060081482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.03862934559583664</internalNodes>
          <leafValues>0.3894760310649872 -0.0539177805185318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.0022526143584400415</internalNodes>
          <leafValues>-0.09663515537977219 0.27904030680656433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.003645897377282381</internalNodes>
          <leafValues>0.0968155786395073 -0.21304123103618622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0010308318305760622</internalNodes>
          <leafValues>0.039688099175691605 -0.48209595680236816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 0.0051273987628519535</internalNodes>
          <leafValues>-0.07446075975894928 0.2720436155796051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.00144661171361804</internalNodes>
          <leafValues>0.11556483805179596 -0.1731249988079071</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 0.04864511638879776</internalNodes>
          <leafValues>0.02988283708691597 -0.6028134822845459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.002509836107492447</internalNodes>
          <leafValues>0.18705333769321442 -0.09742418676614761</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.0004761295276694</internalNodes>
          <leafValues>0.031122371554374695 -0.6030611991882324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0003600945055950433</internalNodes>
          <leafValues>-0.5243596434593201 0.030649740248918533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 0.0003297811490483582</internalNodes>
          <leafValues>-0.16513706743717194 0.113742396235466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.03802088648080826</internalNodes>
          <leafValues>0.4296606183052063 -0.04194024205207825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.032259486615657806</internalNodes>
          <leafValues>-0.05207353085279465 0.3310515880584717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.005625271238386631</internalNodes>
          <leafValues>-0.14120517671108246 0.13590770959854126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.004336724989116192</internalNodes>
          <leafValues>0.056936778128147125 -0.3099626302719116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.00101849518250674</internalNodes>
          <leafValues>-0.08795186877250671 0.19852598011493683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.013579631224274635</internalNodes>
          <leafValues>0.23615649342536926 -0.07713255286216736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.029622768983244896</internalNodes>
          <leafValues>-0.0719120055437088 0.25238388776779175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.00018984376220032573</internalNodes>
          <leafValues>0.05067959055304527 -0.3546161353588104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.00789535790681839</internalNodes>
          <leafValues>-0.09163004159927368 0.1912488043308258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.018346045166254044</internalNodes>
          <leafValues>0.25443217158317566 -0.09518438577651978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.006436334922909737</internalNodes>
          <leafValues>0.2403760850429535 -0.08101383596658707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -9.950534149538726e-05</internalNodes>
          <leafValues>0.14601875841617584 -0.14570634067058563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.020993726328015327</internalNodes>
          <leafValues>0.2687751054763794 -0.073771633207798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.0024570785462856293</internalNodes>
          <leafValues>-0.2554733157157898 0.07729052752256393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.002679179422557354</internalNodes>
          <leafValues>0.07497487962245941 -0.24329973757266998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.005896730348467827</internalNodes>
          <leafValues>0.434447705745697 -0.04240024834871292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.005527961999177933</internalNodes>
          <leafValues>0.21894124150276184 -0.08174177259206772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.000636617885902524</internalNodes>
          <leafValues>-0.17578823864459991 0.09426344186067581</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.230881929397583</internalNodes>
          <leafValues>0.5703043341636658 -0.03551742807030678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 -0.0674663782119751</internalNodes>
          <leafValues>-0.7919734120368958 0.026997599750757217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 0.011867953464388847</internalNodes>
          <leafValues>-0.06764546036720276 0.26466426253318787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.06379535794258118</internalNodes>
          <leafValues>0.02619406022131443 -0.6523647308349609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 0.0035546806175261736</internalNodes>
          <leafValues>-0.07390110939741135 0.22328825294971466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.038369473069906235</internalNodes>
          <leafValues>0.23023954033851624 -0.06633172184228897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.0009537109872326255</internalNodes>
          <leafValues>0.17978069186210632 -0.08060608804225922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.007022412493824959</internalNodes>
          <leafValues>0.05785191431641579 -0.26263028383255005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.0008008613949641585</internalNodes>
          <leafValues>-0.10630808770656586 0.16277407109737396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.18275438249111176</internalNodes>
          <leafValues>-0.019144657999277115 0.7920212149620056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.001430216245353222</internalNodes>
          <leafValues>0.028689466416835785 -0.5958613753318787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 0.09298039227724075</internalNodes>
          <leafValues>0.020246734842658043 -0.6174634695053101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.01535024307668209</internalNodes>
          <leafValues>-0.8166024684906006 0.014841923490166664</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.199421763420105</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 243 -0.008105460554361343</internalNodes>
          <leafValues>0.1970774084329605 -0.16564515233039856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.06696021556854248</internalNodes>
          <leafValues>0.38941097259521484 -0.07266374677419662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.00016454709111712873</internalNodes>
          <leafValues>-0.2317684292793274 0.10598745942115784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.00892051961272955</internalNodes>
          <leafValues>-0.09311486780643463 0.2756428122520447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.012287319637835026</internalNodes>
          <leafValues>0.3856208920478821 -0.06245982646942139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.012925326824188232</internalNodes>
          <leafValues>0.20870009064674377 -0.1168517991900444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.005070466548204422</internalNodes>
          <leafValues>0.36017853021621704 -0.06458861380815506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.007146746851503849</internalNodes>
          <leafValues>-0.6411828398704529 0.03687596321105957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.004572199657559395</internalNodes>
          <leafValues>-0.06498294323682785 0.30945175886154175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.0010338397696614265</internalNodes>
          <leafValues>0.17587493360042572 -0.13016387820243835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.2064109444618225</internalNodes>
          <leafValues>0.08966978639364243 -0.23541885614395142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.013259636238217354</internalNodes>
          <leafValues>-0.12180621922016144 0.1594502329826355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.028787657618522644</internalNodes>
          <leafValues>0.26094624400138855 -0.07530400902032852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.010667480528354645</internalNodes>
          <leafValues>0.2099909484386444 -0.11079321801662445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.0028223341796547174</internalNodes>
          <leafValues>-0.36283934116363525 0.05643908679485321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.007306145504117012</internalNodes>
          <leafValues>0.1877477467060089 -0.1000402569770813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.0030098697170615196</internalNodes>
          <leafValues>0.034360576421022415 -0.5092371106147766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.003406676696613431</internalNodes>
          <leafValues>-0.10386388748884201 0.17032307386398315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 -0.006995458621531725</internalNodes>
          <leafValues>-0.3274429142475128 0.06713885813951492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.015557307749986649</internalNodes>
          <leafValues>0.20405222475528717 -0.09587570279836655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.006116768810898066</internalNodes>
          <leafValues>0.18193630874156952 -0.09462674707174301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.02266068384051323</internalNodes>
          <leafValues>-0.024131614714860916 0.6969962120056152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 -0.0025795036926865578</internalNodes>
          <leafValues>0.07209321856498718 -0.29176923632621765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 -0.00042266285163350403</internalNodes>
          <leafValues>0.08394158631563187 -0.21348053216934204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.03340185433626175</internalNodes>
          <leafValues>-0.0421304777264595 0.45357540249824524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.013490106910467148</internalNodes>
          <leafValues>-0.6805948615074158 0.028048856183886528</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 5.430437522591092e-05</internalNodes>
          <leafValues>-0.12489490211009979 0.14519579708576202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 -0.006376775912940502</internalNodes>
          <leafValues>-0.6303760409355164 0.027768682688474655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 0.0005718228640034795</internalNodes>
          <leafValues>-0.12981456518173218 0.13534964621067047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.002898875158280134</internalNodes>
          <leafValues>0.13839857280254364 -0.11085499078035355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.019654151052236557</internalNodes>
          <leafValues>0.1709504872560501 -0.09481687843799591</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.0195192638784647</internalNodes>
          <leafValues>0.018674178048968315 -0.8671731352806091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.004168049897998571</internalNodes>
          <leafValues>0.030537104234099388 -0.43607190251350403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.009228724054992199</internalNodes>
          <leafValues>-0.09695601463317871 0.1635853797197342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 -0.04904567450284958</internalNodes>
          <leafValues>-0.3347126841545105 0.04958097264170647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.001753390533849597</internalNodes>
          <leafValues>0.07446742057800293 -0.22733308374881744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 -0.07535961270332336</internalNodes>
          <leafValues>0.2546677887439728 -0.06856165081262589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.0009676834451965988</internalNodes>
          <leafValues>0.1518714278936386 -0.10197228938341141</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 0.004960721358656883</internalNodes>
          <leafValues>-0.07683867961168289 0.20175515115261078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.0005639451555907726</internalNodes>
          <leafValues>0.1593260020017624 -0.10881350189447403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.03355161100625992</internalNodes>
          <leafValues>0.18298031389713287 -0.08236438035964966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 0.0380387157201767</internalNodes>
          <leafValues>-0.05605550855398178 0.3360549807548523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.00012730222078971565</internalNodes>
          <leafValues>0.13731181621551514 -0.11369627714157104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.03151589259505272</internalNodes>
          <leafValues>0.06137123331427574 -0.2522621154785156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.027321219444274902</internalNodes>
          <leafValues>0.30922266840934753 -0.055912796407938004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 -0.0037161302752792835</internalNodes>
          <leafValues>0.19314132630825043 -0.09429392963647842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.0013523418456315994</internalNodes>
          <leafValues>0.07068668305873871 -0.20855577290058136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 4.4004533265251666e-05</internalNodes>
          <leafValues>-0.11962386220693588 0.1327913999557495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.05147797614336014</internalNodes>
          <leafValues>-0.04724955931305885 0.3020736575126648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.000832787191029638</internalNodes>
          <leafValues>-0.1898675113916397 0.09772485494613647</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.0835354328155518</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 241 -0.017445329576730728</internalNodes>
          <leafValues>0.29589277505874634 -0.13211189210414886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.007968622259795666</internalNodes>
          <leafValues>0.16109788417816162 -0.17465314269065857</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.0030015544034540653</internalNodes>
          <leafValues>-0.09979008138179779 0.2543363869190216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.0039610546082258224</internalNodes>
          <leafValues>0.21521450579166412 -0.11649888753890991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.009013697504997253</internalNodes>
          <leafValues>-0.09790076315402985 0.19290892779827118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 0.02442818135023117</internalNodes>
          <leafValues>-0.0543418824672699 0.3671770393848419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 -0.0050550801679492</internalNodes>
          <leafValues>0.14065921306610107 -0.13817410171031952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0010261556599289179</internalNodes>
          <leafValues>0.04005776718258858 -0.47637176513671875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.037612803280353546</internalNodes>
          <leafValues>-0.49913325905799866 0.03352015092968941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0012064649490639567</internalNodes>
          <leafValues>-0.06325973570346832 0.31478413939476013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 0.022742856293916702</internalNodes>
          <leafValues>-0.054598018527030945 0.3388686180114746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.06680509448051453</internalNodes>
          <leafValues>-0.4457240700721741 0.045404236763715744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.001083804527297616</internalNodes>
          <leafValues>0.05948133394122124 -0.3233591616153717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.024511028081178665</internalNodes>
          <leafValues>-0.02976536564528942 0.7016597390174866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.0043982528150081635</internalNodes>
          <leafValues>0.18328718841075897 -0.09221111238002777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.021789032965898514</internalNodes>
          <leafValues>-0.07001901417970657 0.24393662810325623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 0.009124107658863068</internalNodes>
          <leafValues>-0.0710197240114212 0.2633025050163269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.005359946750104427</internalNodes>
          <leafValues>0.03385719656944275 -0.5306119322776794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 2.472409869369585e-05</internalNodes>
          <leafValues>-0.1573796421289444 0.10878435522317886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.003834514180198312</internalNodes>
          <leafValues>-0.08605886250734329 0.21186235547065735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.010938087478280067</internalNodes>
          <leafValues>-0.08049117028713226 0.21820281445980072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.0043751029297709465</internalNodes>
          <leafValues>0.16185568273067474 -0.09910321980714798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 2.174948349420447e-05</internalNodes>
          <leafValues>-0.1596243530511856 0.1054319217801094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.02028011903166771</internalNodes>
          <leafValues>0.24461406469345093 -0.06902796030044556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.00570954754948616</internalNodes>
          <leafValues>0.09158889949321747 -0.18859371542930603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.11583063006401062</internalNodes>
          <leafValues>0.5422070622444153 -0.031049072742462158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.0112379752099514</internalNodes>
          <leafValues>-0.5143868327140808 0.03547690808773041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.00851779617369175</internalNodes>
          <leafValues>0.1743982434272766 -0.09705011546611786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 0.004145967774093151</internalNodes>
          <leafValues>-0.1094084158539772 0.16124333441257477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.0998373031616211</internalNodes>
          <leafValues>-0.34942418336868286 0.05005647987127304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 0.08703842759132385</internalNodes>
          <leafValues>-0.035851214081048965 0.47362321615219116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 -0.03717530518770218</internalNodes>
          <leafValues>0.26190564036369324 -0.06254569441080093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.05470220372080803</internalNodes>
          <leafValues>0.019165638834238052 -0.8855220675468445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 0.06250112503767014</internalNodes>
          <leafValues>-0.03283998370170593 0.5439074635505676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.0013370977248996496</internalNodes>
          <leafValues>0.14029452204704285 -0.10921335220336914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 -0.002420905278995633</internalNodes>
          <leafValues>-0.36158430576324463 0.04364752024412155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 0.038519591093063354</internalNodes>
          <leafValues>0.03605221211910248 -0.4150737226009369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.014049477875232697</internalNodes>
          <leafValues>-0.045278314501047134 0.3547474443912506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.0018136887811124325</internalNodes>
          <leafValues>0.16844718158245087 -0.10027442127466202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.01196679100394249</internalNodes>
          <leafValues>0.1701086014509201 -0.0876622274518013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.010287702083587646</internalNodes>
          <leafValues>0.18230976164340973 -0.08706201612949371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.03177750110626221</internalNodes>
          <leafValues>-0.07937277853488922 0.28452029824256897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.001097747590392828</internalNodes>
          <leafValues>0.052095018327236176 -0.2961733341217041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.0025977399200201035</internalNodes>
          <leafValues>0.16403065621852875 -0.10346224904060364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.003535333788022399</internalNodes>
          <leafValues>-0.30602049827575684 0.05457478389143944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.0005106486496515572</internalNodes>
          <leafValues>0.14636871218681335 -0.11327635496854782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.026988092809915543</internalNodes>
          <leafValues>0.30091866850852966 -0.05405750498175621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.008342304266989231</internalNodes>
          <leafValues>-0.049314893782138824 0.3153759837150574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.0026509035378694534</internalNodes>
          <leafValues>0.17757675051689148 -0.11211667209863663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.004097229801118374</internalNodes>
          <leafValues>-0.20368492603302002 0.0773295909166336</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>17 1 2 1 -1.0</_>
        <_>18 1 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 2 1 -1.0</_>
        <_>9 7 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 2 1 -1.0</_>
        <_>15 13 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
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
        <_>12 11 2 2 -1.0</_>
        <_>13 11 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 3 -1.0</_>
        <_>10 6 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 2 3 -1.0</_>
        <_>8 9 1 3 2.0</_>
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
        <_>12 5 2 4 -1.0</_>
        <_>13 5 1 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 2 5 -1.0</_>
        <_>12 5 1 5 2.0</_>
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
        <_>8 11 2 6 -1.0</_>
        <_>9 11 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 7 -1.0</_>
        <_>11 7 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 13 2 7 -1.0</_>
        <_>4 13 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 9 2 8 -1.0</_>
        <_>19 9 1 8 2.0</_>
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
        <_>0 7 2 13 -1.0</_>
        <_>1 7 1 13 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 2 15 -1.0</_>
        <_>17 5 1 15 2.0</_>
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
        <_>11 17 4 2 -1.0</_>
        <_>13 17 2 2 2.0</_>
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
        <_>9 0 4 3 -1.0</_>
        <_>11 0 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 4 3 -1.0</_>
        <_>10 2 2 3 2.0</_>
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
        <_>15 3 4 4 -1.0</_>
        <_>17 3 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 4 5 -1.0</_>
        <_>8 11 2 5 2.0</_>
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
        <_>9 2 4 6 -1.0</_>
        <_>11 2 2 6 2.0</_>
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
        <_>14 10 4 7 -1.0</_>
        <_>16 10 2 7 2.0</_>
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
        <_>16 9 4 9 -1.0</_>
        <_>18 9 2 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 4 10 -1.0</_>
        <_>8 6 2 10 2.0</_>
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
        <_>7 0 4 13 -1.0</_>
        <_>9 0 2 13 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 4 15 -1.0</_>
        <_>2 1 2 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 4 16 -1.0</_>
        <_>9 2 2 16 2.0</_>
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
        <_>3 12 6 2 -1.0</_>
        <_>6 12 3 2 2.0</_>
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
        <_>12 14 6 3 -1.0</_>
        <_>15 14 3 3 2.0</_>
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
        <_>5 17 6 3 -1.0</_>
        <_>8 17 3 3 2.0</_>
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
        <_>7 5 6 4 -1.0</_>
        <_>10 5 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 6 4 -1.0</_>
        <_>13 12 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 6 6 -1.0</_>
        <_>8 0 3 6 2.0</_>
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
        <_>11 13 6 7 -1.0</_>
        <_>14 13 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 6 8 -1.0</_>
        <_>7 12 3 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 6 10 -1.0</_>
        <_>17 8 3 10 2.0</_>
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
        <_>5 4 6 13 -1.0</_>
        <_>8 4 3 13 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 6 16 -1.0</_>
        <_>16 4 3 16 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 8 1 -1.0</_>
        <_>10 12 4 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 8 1 -1.0</_>
        <_>12 17 4 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 8 2 -1.0</_>
        <_>10 0 4 2 2.0</_>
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
        <_>2 9 8 10 -1.0</_>
        <_>6 9 4 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 8 12 -1.0</_>
        <_>15 8 4 12 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 8 13 -1.0</_>
        <_>12 7 4 13 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 14 -1.0</_>
        <_>15 0 4 14 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 8 16 -1.0</_>
        <_>5 3 4 16 2.0</_>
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
        <_>5 11 10 2 -1.0</_>
        <_>10 11 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 15 10 3 -1.0</_>
        <_>12 15 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 6 -1.0</_>
        <_>15 3 5 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 12 1 -1.0</_>
        <_>6 3 6 1 2.0</_>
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
        <_>4 19 12 1 -1.0</_>
        <_>10 19 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 12 2 -1.0</_>
        <_>6 5 6 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 14 4 -1.0</_>
        <_>13 14 7 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 14 6 -1.0</_>
        <_>9 14 7 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 14 16 -1.0</_>
        <_>12 2 7 16 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 16 7 -1.0</_>
        <_>11 4 8 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 18 1 -1.0</_>
        <_>9 16 9 1 2.0</_>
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
        <_>1 17 18 3 -1.0</_>
        <_>10 17 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 20 8 -1.0</_>
        <_>10 7 10 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 10 1 4 -1.0</_>
        <_>17 12 1 2 2.0</_>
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
        <_>4 10 1 6 -1.0</_>
        <_>4 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 1 12 -1.0</_>
        <_>16 11 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 1 16 -1.0</_>
        <_>16 11 1 8 2.0</_>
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
        <_>2 3 2 2 -1.0</_>
        <_>2 4 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 2 -1.0</_>
        <_>9 13 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 4 -1.0</_>
        <_>17 4 2 2 2.0</_>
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
        <_>1 11 2 6 -1.0</_>
        <_>1 14 2 3 2.0</_>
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
        <_>4 11 2 8 -1.0</_>
        <_>4 15 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 3 2 -1.0</_>
        <_>12 15 3 1 2.0</_>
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
        <_>7 7 3 4 -1.0</_>
        <_>7 9 3 2 2.0</_>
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
        <_>2 4 3 14 -1.0</_>
        <_>2 11 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 3 16 -1.0</_>
        <_>13 9 3 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 4 2 -1.0</_>
        <_>4 1 4 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 4 4 -1.0</_>
        <_>8 17 4 2 2.0</_>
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
        <_>0 7 4 8 -1.0</_>
        <_>0 11 4 4 2.0</_>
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
        <_>5 13 5 2 -1.0</_>
        <_>5 14 5 1 2.0</_>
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
        <_>15 9 5 4 -1.0</_>
        <_>15 11 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 5 6 -1.0</_>
        <_>8 4 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 5 6 -1.0</_>
        <_>13 13 5 3 2.0</_>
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
        <_>1 13 5 6 -1.0</_>
        <_>1 16 5 3 2.0</_>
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
        <_>15 8 5 10 -1.0</_>
        <_>15 13 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 6 2 -1.0</_>
        <_>7 12 6 1 2.0</_>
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
        <_>4 11 6 4 -1.0</_>
        <_>4 13 6 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 6 4 -1.0</_>
        <_>8 13 6 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 6 4 -1.0</_>
        <_>11 18 6 2 2.0</_>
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
        <_>3 16 7 2 -1.0</_>
        <_>3 17 7 1 2.0</_>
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
        <_>5 16 7 4 -1.0</_>
        <_>5 18 7 2 2.0</_>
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
        <_>0 6 7 10 -1.0</_>
        <_>0 11 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 7 18 -1.0</_>
        <_>4 9 7 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 8 2 -1.0</_>
        <_>6 13 8 1 2.0</_>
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
        <_>7 8 8 6 -1.0</_>
        <_>7 11 8 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 8 8 -1.0</_>
        <_>5 6 8 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 8 16 -1.0</_>
        <_>10 10 8 8 2.0</_>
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
        <_>9 0 10 2 -1.0</_>
        <_>9 1 10 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 10 2 -1.0</_>
        <_>1 15 10 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 10 2 -1.0</_>
        <_>2 17 10 1 2.0</_>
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
        <_>9 11 11 8 -1.0</_>
        <_>9 15 11 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 12 6 -1.0</_>
        <_>4 12 12 3 2.0</_>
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
        <_>3 7 13 2 -1.0</_>
        <_>3 8 13 1 2.0</_>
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
        <_>2 10 13 10 -1.0</_>
        <_>2 15 13 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 13 12 -1.0</_>
        <_>1 10 13 6 2.0</_>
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
        <_>4 12 14 8 -1.0</_>
        <_>4 16 14 4 2.0</_>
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
        <_>2 11 15 8 -1.0</_>
        <_>2 15 15 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 15 10 -1.0</_>
        <_>1 11 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 16 4 -1.0</_>
        <_>0 18 16 2 2.0</_>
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
        <_>1 6 18 8 -1.0</_>
        <_>1 10 18 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 18 14 -1.0</_>
        <_>2 11 18 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 18 16 -1.0</_>
        <_>0 11 18 8 2.0</_>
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
        <_>17 13 3 1 -1.0</_>
        <_>18 13 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 14 3 1 -1.0</_>
        <_>17 14 1 1 3.0</_>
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
        <_>4 5 3 2 -1.0</_>
        <_>5 5 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 3 2 -1.0</_>
        <_>5 9 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 3 2 -1.0</_>
        <_>12 13 1 2 3.0</_>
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
        <_>10 8 3 4 -1.0</_>
        <_>11 8 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 3 4 -1.0</_>
        <_>16 9 1 4 3.0</_>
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
        <_>9 5 3 5 -1.0</_>
        <_>10 5 1 5 3.0</_>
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
        <_>6 7 3 5 -1.0</_>
        <_>7 7 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 3 5 -1.0</_>
        <_>12 9 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 5 -1.0</_>
        <_>11 14 1 5 3.0</_>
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
        <_>16 1 3 6 -1.0</_>
        <_>17 1 1 6 3.0</_>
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
        <_>14 12 3 6 -1.0</_>
        <_>15 12 1 6 3.0</_>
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
        <_>10 12 3 7 -1.0</_>
        <_>11 12 1 7 3.0</_>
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
        <_>0 1 3 9 -1.0</_>
        <_>1 1 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 9 -1.0</_>
        <_>7 3 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 9 -1.0</_>
        <_>10 9 1 9 3.0</_>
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
        <_>3 2 3 11 -1.0</_>
        <_>4 2 1 11 3.0</_>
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
        <_>5 7 3 11 -1.0</_>
        <_>6 7 1 11 3.0</_>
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
        <_>17 1 3 12 -1.0</_>
        <_>18 1 1 12 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 13 -1.0</_>
        <_>7 3 1 13 3.0</_>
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
        <_>2 6 3 13 -1.0</_>
        <_>3 6 1 13 3.0</_>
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
        <_>2 0 3 17 -1.0</_>
        <_>3 0 1 17 3.0</_>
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
        <_>13 3 6 2 -1.0</_>
        <_>15 3 2 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 6 2 -1.0</_>
        <_>16 9 2 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 17 6 2 -1.0</_>
        <_>6 17 2 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 6 3 -1.0</_>
        <_>10 10 2 3 3.0</_>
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
        <_>7 2 6 4 -1.0</_>
        <_>9 2 2 4 3.0</_>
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
        <_>0 15 6 4 -1.0</_>
        <_>2 15 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 16 6 4 -1.0</_>
        <_>15 16 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 6 5 -1.0</_>
        <_>15 9 2 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 6 5 -1.0</_>
        <_>10 12 2 5 3.0</_>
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
        <_>0 0 6 8 -1.0</_>
        <_>2 0 2 8 3.0</_>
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
        <_>8 2 6 9 -1.0</_>
        <_>10 2 2 9 3.0</_>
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
        <_>11 9 6 9 -1.0</_>
        <_>13 9 2 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 6 11 -1.0</_>
        <_>4 3 2 11 3.0</_>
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
        <_>7 2 6 15 -1.0</_>
        <_>9 2 2 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 15 -1.0</_>
        <_>7 4 2 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 20 -1.0</_>
        <_>10 0 2 20 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 9 1 -1.0</_>
        <_>3 2 3 1 3.0</_>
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
        <_>11 8 9 1 -1.0</_>
        <_>14 8 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 9 1 -1.0</_>
        <_>10 11 3 1 3.0</_>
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
        <_>11 12 9 2 -1.0</_>
        <_>14 12 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 9 3 -1.0</_>
        <_>4 11 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 9 3 -1.0</_>
        <_>6 17 3 3 3.0</_>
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
        <_>9 5 9 5 -1.0</_>
        <_>12 5 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 5 -1.0</_>
        <_>8 9 3 5 3.0</_>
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
        <_>6 9 9 7 -1.0</_>
        <_>9 9 3 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 9 8 -1.0</_>
        <_>3 0 3 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 9 8 -1.0</_>
        <_>6 6 3 8 3.0</_>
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
        <_>6 5 9 13 -1.0</_>
        <_>9 5 3 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 12 1 -1.0</_>
        <_>10 4 4 1 3.0</_>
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
        <_>2 5 12 2 -1.0</_>
        <_>6 5 4 2 3.0</_>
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
        <_>8 4 12 10 -1.0</_>
        <_>12 4 4 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 12 11 -1.0</_>
        <_>6 4 4 11 3.0</_>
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
        <_>3 9 15 3 -1.0</_>
        <_>8 9 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 18 1 -1.0</_>
        <_>6 1 6 1 3.0</_>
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
        <_>2 3 18 13 -1.0</_>
        <_>8 3 6 13 3.0</_>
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
        <_>17 12 1 3 -1.0</_>
        <_>17 13 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 15 1 3 -1.0</_>
        <_>7 16 1 1 3.0</_>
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
        <_>0 5 1 15 -1.0</_>
        <_>0 10 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 3 -1.0</_>
        <_>1 1 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 2 3 -1.0</_>
        <_>11 7 2 1 3.0</_>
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
        <_>12 0 2 15 -1.0</_>
        <_>12 5 2 5 3.0</_>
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
        <_>2 14 3 6 -1.0</_>
        <_>2 16 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 6 -1.0</_>
        <_>10 16 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 3 9 -1.0</_>
        <_>16 7 3 3 3.0</_>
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
        <_>11 14 4 3 -1.0</_>
        <_>11 15 4 1 3.0</_>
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
        <_>4 0 4 6 -1.0</_>
        <_>4 2 4 2 3.0</_>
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
        <_>9 3 5 6 -1.0</_>
        <_>9 5 5 2 3.0</_>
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
        <_>15 12 5 6 -1.0</_>
        <_>15 14 5 2 3.0</_>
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
        <_>7 11 5 9 -1.0</_>
        <_>7 14 5 3 3.0</_>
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
        <_>4 12 6 3 -1.0</_>
        <_>4 13 6 1 3.0</_>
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
        <_>10 7 6 12 -1.0</_>
        <_>10 11 6 4 3.0</_>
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
        <_>3 6 7 3 -1.0</_>
        <_>3 7 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 7 3 -1.0</_>
        <_>12 10 7 1 3.0</_>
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
        <_>13 1 7 12 -1.0</_>
        <_>13 5 7 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 7 15 -1.0</_>
        <_>5 9 7 5 3.0</_>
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
        <_>10 0 8 3 -1.0</_>
        <_>10 1 8 1 3.0</_>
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
        <_>9 1 9 3 -1.0</_>
        <_>9 2 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 9 3 -1.0</_>
        <_>5 3 9 1 3.0</_>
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
        <_>11 15 9 3 -1.0</_>
        <_>11 16 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 9 6 -1.0</_>
        <_>8 4 9 2 3.0</_>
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
        <_>3 14 9 6 -1.0</_>
        <_>3 16 9 2 3.0</_>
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
        <_>6 5 9 15 -1.0</_>
        <_>6 10 9 5 3.0</_>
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
        <_>1 16 10 3 -1.0</_>
        <_>1 17 10 1 3.0</_>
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
        <_>9 7 11 6 -1.0</_>
        <_>9 9 11 2 3.0</_>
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
        <_>0 15 12 3 -1.0</_>
        <_>0 16 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 6 -1.0</_>
        <_>8 16 12 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 12 9 -1.0</_>
        <_>8 9 12 3 3.0</_>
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
        <_>0 1 13 6 -1.0</_>
        <_>0 3 13 2 3.0</_>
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
        <_>3 11 14 6 -1.0</_>
        <_>3 13 14 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 14 15 -1.0</_>
        <_>2 9 14 5 3.0</_>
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
        <_>1 7 16 12 -1.0</_>
        <_>1 11 16 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 17 6 -1.0</_>
        <_>1 3 17 2 3.0</_>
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
        <_>11 0 2 2 -1.0</_>
        <_>12 0 1 1 2.0</_>
        <_>11 1 1 1 2.0</_>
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
        <_>11 8 2 8 -1.0</_>
        <_>12 8 1 4 2.0</_>
        <_>11 12 1 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 2 8 -1.0</_>
        <_>14 11 1 4 2.0</_>
        <_>13 15 1 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 2 12 -1.0</_>
        <_>10 2 1 6 2.0</_>
        <_>9 8 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 2 14 -1.0</_>
        <_>1 5 1 7 2.0</_>
        <_>0 12 1 7 2.0</_>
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
        <_>2 1 4 6 -1.0</_>
        <_>4 1 2 3 2.0</_>
        <_>2 4 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 4 6 -1.0</_>
        <_>3 10 2 3 2.0</_>
        <_>1 13 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 4 6 -1.0</_>
        <_>5 14 2 3 2.0</_>
        <_>3 17 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 4 8 -1.0</_>
        <_>15 0 2 4 2.0</_>
        <_>13 4 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 4 8 -1.0</_>
        <_>15 4 2 4 2.0</_>
        <_>13 8 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 4 8 -1.0</_>
        <_>3 8 2 4 2.0</_>
        <_>1 12 2 4 2.0</_>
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
        <_>0 10 6 4 -1.0</_>
        <_>3 10 3 2 2.0</_>
        <_>0 12 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 6 4 -1.0</_>
        <_>10 16 3 2 2.0</_>
        <_>7 18 3 2 2.0</_>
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
        <_>1 2 6 10 -1.0</_>
        <_>4 2 3 5 2.0</_>
        <_>1 7 3 5 2.0</_>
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
        <_>0 6 8 4 -1.0</_>
        <_>4 6 4 2 2.0</_>
        <_>0 8 4 2 2.0</_>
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
        <_>12 4 8 6 -1.0</_>
        <_>16 4 4 3 2.0</_>
        <_>12 7 4 3 2.0</_>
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
        <_>1 16 10 2 -1.0</_>
        <_>6 16 5 1 2.0</_>
        <_>1 17 5 1 2.0</_>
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
        <_>10 15 10 4 -1.0</_>
        <_>15 15 5 2 2.0</_>
        <_>10 17 5 2 2.0</_>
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
        <_>0 0 14 2 -1.0</_>
        <_>7 0 7 1 2.0</_>
        <_>0 1 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 14 6 -1.0</_>
        <_>11 13 7 3 2.0</_>
        <_>4 16 7 3 2.0</_>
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
        <_>4 0 16 4 -1.0</_>
        <_>12 0 8 2 2.0</_>
        <_>4 2 8 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 16 10 -1.0</_>
        <_>10 9 8 5 2.0</_>
        <_>2 14 8 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 18 18 2 -1.0</_>
        <_>11 18 9 1 2.0</_>
        <_>2 19 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 18 16 -1.0</_>
        <_>10 0 9 8 2.0</_>
        <_>1 8 9 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 20 4 -1.0</_>
        <_>10 9 10 2 2.0</_>
        <_>0 11 10 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
