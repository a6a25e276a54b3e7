<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9970883902299847</minHitRate>
    <maxFalseAlarm>0.49292809473655774</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>19</maxWeakCount>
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
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.5232611894607544</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 61 0.000563950277864933</internalNodes>
          <leafValues>-0.3949388861656189 0.7226760983467102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.005178311839699745</internalNodes>
          <leafValues>0.3734171986579895 -0.6029592156410217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.0025224112905561924</internalNodes>
          <leafValues>0.4926378130912781 -0.36243051290512085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.021329304203391075</internalNodes>
          <leafValues>-0.4068411886692047 0.39476609230041504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.0010191709734499454</internalNodes>
          <leafValues>-0.27001631259918213 0.5616487264633179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.006195293739438057</internalNodes>
          <leafValues>0.31672850251197815 -0.45184406638145447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.003385215997695923</internalNodes>
          <leafValues>0.594957172870636 -0.22907882928848267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.08878394961357117</internalNodes>
          <leafValues>-0.22505100071430206 0.5583668947219849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.007119304966181517</internalNodes>
          <leafValues>-0.35808488726615906 0.4256148934364319</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2345937490463257</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 61 0.0012530696112662554</internalNodes>
          <leafValues>-0.27862492203712463 0.6396641731262207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.01376338116824627</internalNodes>
          <leafValues>0.49522972106933594 -0.36714982986450195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.03341381624341011</internalNodes>
          <leafValues>-0.3435958921909332 0.4271710216999054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0025185069534927607</internalNodes>
          <leafValues>0.5076324343681335 -0.31029000878334045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.001063509494997561</internalNodes>
          <leafValues>-0.19518405199050903 0.637371838092804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.009226363152265549</internalNodes>
          <leafValues>-0.4295502007007599 0.3373069167137146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.09929175674915314</internalNodes>
          <leafValues>-0.22617459297180176 0.5512375235557556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.06326420605182648</internalNodes>
          <leafValues>-0.2735673487186432 0.4639996290206909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0032387105748057365</internalNodes>
          <leafValues>-0.23857411742210388 0.49800345301628113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.0013965549878776073</internalNodes>
          <leafValues>-0.32131659984588623 0.42981579899787903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.014071080833673477</internalNodes>
          <leafValues>0.5791641473770142 -0.19694066047668457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.014146531000733376</internalNodes>
          <leafValues>-0.28804710507392883 0.39819541573524475</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.465404748916626</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 135 -0.015495401807129383</internalNodes>
          <leafValues>0.44479578733444214 -0.40520820021629333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.004541757516562939</internalNodes>
          <leafValues>0.4743620753288269 -0.3401453495025635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.01240511704236269</internalNodes>
          <leafValues>-0.4593132436275482 0.3137888014316559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0011975805973634124</internalNodes>
          <leafValues>0.5400881171226501 -0.25078943371772766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.0010654630605131388</internalNodes>
          <leafValues>-0.22148701548576355 0.6007190346717834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0004932649899274111</internalNodes>
          <leafValues>0.1785765439271927 -0.7377026677131653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 4.096904012840241e-05</internalNodes>
          <leafValues>-0.585997462272644 0.1754751056432724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0036581975873559713</internalNodes>
          <leafValues>-0.7019688487052917 0.1376505196094513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.013024332001805305</internalNodes>
          <leafValues>-0.31064823269844055 0.35408854484558105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.0012116243597120047</internalNodes>
          <leafValues>0.35991573333740234 -0.3141314387321472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.034209880977869034</internalNodes>
          <leafValues>-0.34157079458236694 0.3277668058872223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.07811474800109863</internalNodes>
          <leafValues>0.702860414981842 -0.14745303988456726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.006731143221259117</internalNodes>
          <leafValues>0.16430222988128662 -0.6904993653297424</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.388473629951477</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 20 -0.013272643089294434</internalNodes>
          <leafValues>0.38817480206489563 -0.4545479714870453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.017552386969327927</internalNodes>
          <leafValues>0.401965469121933 -0.37315794825553894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.00508628785610199</internalNodes>
          <leafValues>0.5654069185256958 -0.25977128744125366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.012766385450959206</internalNodes>
          <leafValues>-0.2663736343383789 0.5597895383834839</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.001726876595057547</internalNodes>
          <leafValues>-0.22475630044937134 0.5451937317848206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.001779745565727353</internalNodes>
          <leafValues>-0.7551865577697754 0.1938914805650711</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.03078485280275345</internalNodes>
          <leafValues>-0.22867807745933533 0.6421989798545837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.024717852473258972</internalNodes>
          <leafValues>0.5448142290115356 -0.18961593508720398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.002634946722537279</internalNodes>
          <leafValues>0.4363625943660736 -0.2507498562335968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.0013184554409235716</internalNodes>
          <leafValues>0.16772925853729248 -0.6658161282539368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0013527030823752284</internalNodes>
          <leafValues>0.4537777304649353 -0.22991931438446045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 7.731615914963186e-05</internalNodes>
          <leafValues>-0.543581485748291 0.18093816936016083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.002719403710216284</internalNodes>
          <leafValues>-0.2285856008529663 0.4520593285560608</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.308353066444397</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 51 0.030835364013910294</internalNodes>
          <leafValues>-0.38333702087402344 0.43416619300842285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.0018861982971429825</internalNodes>
          <leafValues>-0.4014950096607208 0.3089095652103424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0009927875362336636</internalNodes>
          <leafValues>-0.25920432806015015 0.457439124584198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.0033888663165271282</internalNodes>
          <leafValues>0.550805389881134 -0.18839463591575623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.023638572543859482</internalNodes>
          <leafValues>0.5292636156082153 -0.21313005685806274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.09043827652931213</internalNodes>
          <leafValues>-0.2382386028766632 0.5295208692550659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.0013739803107455373</internalNodes>
          <leafValues>-0.23600108921527863 0.4631333351135254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0005954422522336245</internalNodes>
          <leafValues>-0.6920901536941528 0.1619824320077896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.011460285633802414</internalNodes>
          <leafValues>0.14668962359428406 -0.6885461211204529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.018001098185777664</internalNodes>
          <leafValues>-0.412251353263855 0.22010208666324615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.007324350066483021</internalNodes>
          <leafValues>0.3887477517127991 -0.25669777393341064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0009581134072504938</internalNodes>
          <leafValues>0.44314056634902954 -0.23128671944141388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.012569510377943516</internalNodes>
          <leafValues>0.5761651396751404 -0.1670951545238495</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.2334610223770142</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 0.009353607892990112</internalNodes>
          <leafValues>-0.5100340247154236 0.2560255229473114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.03987470641732216</internalNodes>
          <leafValues>-0.2988578677177429 0.4160914421081543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0029158215038478374</internalNodes>
          <leafValues>-0.29483649134635925 0.3796321153640747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.018534399569034576</internalNodes>
          <leafValues>-0.662512481212616 0.16144417226314545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.02203284576535225</internalNodes>
          <leafValues>-0.2801327705383301 0.38741061091423035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.001630700659006834</internalNodes>
          <leafValues>-0.25270065665245056 0.48545151948928833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.018850572407245636</internalNodes>
          <leafValues>0.4352472424507141 -0.2525826394557953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0044086286798119545</internalNodes>
          <leafValues>-0.5898376107215881 0.17734436690807343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.0017544000875204802</internalNodes>
          <leafValues>0.5683038234710693 -0.18461062014102936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0007635049987584352</internalNodes>
          <leafValues>0.14534300565719604 -0.7531335949897766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0011454718187451363</internalNodes>
          <leafValues>-0.2572665512561798 0.4181836247444153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.028940539807081223</internalNodes>
          <leafValues>-0.2604716420173645 0.3653874397277832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.02549484185874462</internalNodes>
          <leafValues>0.5190857648849487 -0.18216076493263245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0076773702166974545</internalNodes>
          <leafValues>-0.27501288056373596 0.3179722726345062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.022853150963783264</internalNodes>
          <leafValues>0.505399227142334 -0.2190895825624466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.002376351272687316</internalNodes>
          <leafValues>0.321887344121933 -0.27454569935798645</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.0352587699890137</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 39 0.016719505190849304</internalNodes>
          <leafValues>-0.23445956408977509 0.47489768266677856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.004731957800686359</internalNodes>
          <leafValues>0.1915619820356369 -0.54183429479599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.025514859706163406</internalNodes>
          <leafValues>0.30261746048927307 -0.3406221270561218</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0017496729269623756</internalNodes>
          <leafValues>0.5473921895027161 -0.19190827012062073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 0.000954321410972625</internalNodes>
          <leafValues>0.1629886031150818 -0.7072005867958069</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.08717352151870728</internalNodes>
          <leafValues>-0.2164607048034668 0.4833381474018097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.004165911115705967</internalNodes>
          <leafValues>0.47850868105888367 -0.217093363404274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.010937497019767761</internalNodes>
          <leafValues>-0.26696211099624634 0.3433855473995209</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.056909773498773575</internalNodes>
          <leafValues>0.6336888670921326 -0.14162777364253998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.0007781727472320199</internalNodes>
          <leafValues>-0.5880382657051086 0.17536620795726776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 0.006959180347621441</internalNodes>
          <leafValues>-0.2829681932926178 0.3329949676990509</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.0007409052923321724</internalNodes>
          <leafValues>-0.2045625001192093 0.43099555373191833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.009321094490587711</internalNodes>
          <leafValues>0.4495698809623718 -0.20093804597854614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0008497037342749536</internalNodes>
          <leafValues>0.1623845249414444 -0.5794302225112915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.007323532830923796</internalNodes>
          <leafValues>0.5775957703590393 -0.16107763350009918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.005048913881182671</internalNodes>
          <leafValues>0.4589439928531647 -0.1876961886882782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.0026544341817498207</internalNodes>
          <leafValues>0.3782244622707367 -0.23089034855365753</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3967130184173584</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.06755094230175018</internalNodes>
          <leafValues>-0.22873732447624207 0.6266036629676819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.004309374839067459</internalNodes>
          <leafValues>0.4314623475074768 -0.20912334322929382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.019791703671216965</internalNodes>
          <leafValues>-0.30567097663879395 0.3254672586917877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0009212630102410913</internalNodes>
          <leafValues>-0.25062844157218933 0.36923402547836304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.003974830731749535</internalNodes>
          <leafValues>-0.4217594563961029 0.22770312428474426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.007685089483857155</internalNodes>
          <leafValues>-0.19669881463050842 0.48748132586479187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.0012298894580453634</internalNodes>
          <leafValues>-0.411400705575943 0.2487809807062149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.003796151839196682</internalNodes>
          <leafValues>0.14295291900634766 -0.6437712907791138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.02799093723297119</internalNodes>
          <leafValues>-0.25500816106796265 0.4172598421573639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.0028950029518455267</internalNodes>
          <leafValues>-0.7338048815727234 0.12960371375083923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.0012197012547403574</internalNodes>
          <leafValues>0.40702036023139954 -0.20550337433815002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.005124804563820362</internalNodes>
          <leafValues>-0.6972599625587463 0.12464925646781921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.006071160547435284</internalNodes>
          <leafValues>0.19115589559078217 -0.38535740971565247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.06764216721057892</internalNodes>
          <leafValues>-0.20934857428073883 0.44253140687942505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.0023236717097461224</internalNodes>
          <leafValues>-0.18286247551441193 0.49433425068855286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.007695806212723255</internalNodes>
          <leafValues>0.4581330418586731 -0.192632794380188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.0032342751510441303</internalNodes>
          <leafValues>-0.2598485052585602 0.3346284329891205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.000924146210309118</internalNodes>
          <leafValues>-0.5913055539131165 0.12907403707504272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0005418248474597931</internalNodes>
          <leafValues>-0.17565762996673584 0.4820517301559448</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.2391403913497925</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.026813354343175888</internalNodes>
          <leafValues>-0.3906864821910858 0.2835598886013031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.0010474369628354907</internalNodes>
          <leafValues>0.14217868447303772 -0.7066583633422852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.0008567463373765349</internalNodes>
          <leafValues>-0.24530228972434998 0.430222749710083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0012871881481260061</internalNodes>
          <leafValues>-0.22986024618148804 0.4816194772720337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.052974723279476166</internalNodes>
          <leafValues>-0.29245543479919434 0.33872342109680176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.007288184016942978</internalNodes>
          <leafValues>-0.36434563994407654 0.27651089429855347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.0011579575948417187</internalNodes>
          <leafValues>-0.19984851777553558 0.5165613889694214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.004167103208601475</internalNodes>
          <leafValues>0.43215927481651306 -0.1910175383090973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.0006350230542011559</internalNodes>
          <leafValues>-0.4092161953449249 0.23440715670585632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0008465430582873523</internalNodes>
          <leafValues>-0.6675271987915039 0.12644898891448975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.005492369644343853</internalNodes>
          <leafValues>0.45981326699256897 -0.1953238695859909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.0013264057924970984</internalNodes>
          <leafValues>-0.5928303003311157 0.1472596675157547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0010981271043419838</internalNodes>
          <leafValues>-0.21770143508911133 0.42957615852355957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.016477156430482864</internalNodes>
          <leafValues>0.6088594198226929 -0.1657460480928421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.1663985252380371</internalNodes>
          <leafValues>0.558354914188385 -0.16495728492736816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.10673458129167557</internalNodes>
          <leafValues>0.33901315927505493 -0.26687872409820557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.001510396134108305</internalNodes>
          <leafValues>0.8452552556991577 -0.10250572860240936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.002985280705615878</internalNodes>
          <leafValues>-0.16150754690170288 0.48422321677207947</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.016128420829773</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 10 -0.0028619710355997086</internalNodes>
          <leafValues>0.43531525135040283 -0.29733583331108093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.019011709839105606</internalNodes>
          <leafValues>0.36983200907707214 -0.309073805809021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.0032881293445825577</internalNodes>
          <leafValues>0.19236353039741516 -0.5863898992538452</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.0025231516920030117</internalNodes>
          <leafValues>0.5072779059410095 -0.21747004985809326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.002931654918938875</internalNodes>
          <leafValues>-0.18085235357284546 0.49550533294677734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.0038160309195518494</internalNodes>
          <leafValues>-0.19569973647594452 0.5093631148338318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.003222465980798006</internalNodes>
          <leafValues>0.8196389079093933 -0.11680350452661514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.010285429656505585</internalNodes>
          <leafValues>-0.26147326827049255 0.3573654890060425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.005156279541552067</internalNodes>
          <leafValues>-0.169695183634758 0.573494017124176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.0008732631104066968</internalNodes>
          <leafValues>0.48932892084121704 -0.1925307959318161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.006149411667138338</internalNodes>
          <leafValues>0.4117048680782318 -0.22154659032821655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.0021591726690530777</internalNodes>
          <leafValues>0.48766210675239563 -0.2006409764289856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.0029018581844866276</internalNodes>
          <leafValues>-0.5210295915603638 0.19234846532344818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.004625908099114895</internalNodes>
          <leafValues>-0.30500876903533936 0.30616235733032227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.06851756572723389</internalNodes>
          <leafValues>-0.8021458387374878 0.12106103450059891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.0002888804883696139</internalNodes>
          <leafValues>-0.6490604281425476 0.13844028115272522</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.1923161745071411</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 12 -0.0036727995611727238</internalNodes>
          <leafValues>0.34862521290779114 -0.46393606066703796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.03991221636533737</internalNodes>
          <leafValues>-0.3225521445274353 0.5238991379737854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.015464214608073235</internalNodes>
          <leafValues>0.5167157053947449 -0.26206496357917786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.1536138355731964</internalNodes>
          <leafValues>-0.28393104672431946 0.5613898634910583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.038091905415058136</internalNodes>
          <leafValues>0.17010702192783356 -0.7845439910888672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.002953820861876011</internalNodes>
          <leafValues>0.5832821130752563 -0.23542623221874237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.010199960321187973</internalNodes>
          <leafValues>0.41309139132499695 -0.297450453042984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.009030227549374104</internalNodes>
          <leafValues>-0.20714351534843445 0.6676498055458069</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.008090293034911156</internalNodes>
          <leafValues>0.16001790761947632 -0.7901455163955688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.012683264911174774</internalNodes>
          <leafValues>-0.24191467463970184 0.4659547507762909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.000331893446855247</internalNodes>
          <leafValues>-0.3816348612308502 0.3065161108970642</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.00102324690669775</internalNodes>
          <leafValues>0.8047444224357605 -0.15943515300750732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0014612339437007904</internalNodes>
          <leafValues>0.46928098797798157 -0.21534526348114014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.039398759603500366</internalNodes>
          <leafValues>-0.3087557554244995 0.3739987909793854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.0016995039768517017</internalNodes>
          <leafValues>0.7933967709541321 -0.14892823994159698</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.2085050344467163</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 110 0.1362827718257904</internalNodes>
          <leafValues>-0.24997280538082123 0.4411609172821045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.0653131753206253</internalNodes>
          <leafValues>-0.26835933327674866 0.47763609886169434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.0009501625318080187</internalNodes>
          <leafValues>-0.3272843062877655 0.39360255002975464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.0016017784364521503</internalNodes>
          <leafValues>0.14770916104316711 -0.8139340877532959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0034181552473455667</internalNodes>
          <leafValues>0.4291367828845978 -0.3097657859325409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.043180935084819794</internalNodes>
          <leafValues>0.17975132167339325 -0.6449184417724609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.00011903730046469718</internalNodes>
          <leafValues>0.3604947030544281 -0.3031887114048004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.028151821345090866</internalNodes>
          <leafValues>-0.16566626727581024 0.6055063009262085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.020732779055833817</internalNodes>
          <leafValues>-0.3460700213909149 0.36356842517852783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.0022940547205507755</internalNodes>
          <leafValues>0.531363844871521 -0.19737716019153595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.004712267778813839</internalNodes>
          <leafValues>0.5694860219955444 -0.18381911516189575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.11740073561668396</internalNodes>
          <leafValues>-0.14890168607234955 0.6284425854682922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.023723814636468887</internalNodes>
          <leafValues>0.20987644791603088 -0.6565264463424683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.0063982815481722355</internalNodes>
          <leafValues>-0.2391594648361206 0.526914656162262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.0072636292316019535</internalNodes>
          <leafValues>0.25052666664123535 -0.4619112014770508</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.0171579122543335</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 25 0.006702176295220852</internalNodes>
          <leafValues>0.22336700558662415 -0.6120074987411499</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.012268152087926865</internalNodes>
          <leafValues>-0.16328813135623932 0.9235471487045288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.002042644890025258</internalNodes>
          <leafValues>0.20605923235416412 -0.7486274242401123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.0019391437526792288</internalNodes>
          <leafValues>-0.18142707645893097 0.9321397542953491</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.003989864140748978</internalNodes>
          <leafValues>0.7472987174987793 -0.13923488557338715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.017670072615146637</internalNodes>
          <leafValues>-0.3674929440021515 0.38830697536468506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.0013441519113257527</internalNodes>
          <leafValues>0.8832072019577026 -0.1528892070055008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0006198806222528219</internalNodes>
          <leafValues>0.6783032417297363 -0.16327211260795593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.005489187315106392</internalNodes>
          <leafValues>-0.1686592549085617 0.6661575436592102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.05260086432099342</internalNodes>
          <leafValues>-0.2555757761001587 0.5185355544090271</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.008839203044772148</internalNodes>
          <leafValues>0.49381500482559204 -0.34710389375686646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.002959388541057706</internalNodes>
          <leafValues>0.7028232216835022 -0.21454475820064545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.03548865020275116</internalNodes>
          <leafValues>-0.19028808176517487 0.5818890333175659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.0009378934046253562</internalNodes>
          <leafValues>-0.20570306479930878 0.6060126423835754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.05406875163316727</internalNodes>
          <leafValues>-0.3042159676551819 0.4425514340400696</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.4864884614944458</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 -1.4590426872018725e-05</internalNodes>
          <leafValues>0.5520550608634949 -0.40176576375961304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.00026669615181162953</internalNodes>
          <leafValues>0.6107369661331177 -0.3124973773956299</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.005826886277645826</internalNodes>
          <leafValues>-0.24666549265384674 0.7258468270301819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.0035242969170212746</internalNodes>
          <leafValues>-0.19659917056560516 0.9040427207946777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.0053054881282150745</internalNodes>
          <leafValues>-0.7061682939529419 0.3002795875072479</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.00024746143026277423</internalNodes>
          <leafValues>0.4174824655056 -0.5068661570549011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.004761888645589352</internalNodes>
          <leafValues>0.44886264204978943 -0.41084346175193787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.002827058546245098</internalNodes>
          <leafValues>0.6441624164581299 -0.28056806325912476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0004188729217275977</internalNodes>
          <leafValues>0.5742866396903992 -0.2845621407032013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.0034405929036438465</internalNodes>
          <leafValues>0.3552914261817932 -0.5323312282562256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.001590987667441368</internalNodes>
          <leafValues>-0.23556149005889893 0.867264986038208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.0012557914014905691</internalNodes>
          <leafValues>-0.19047895073890686 0.8239426016807556</leafValues>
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
        <_>8 8 2 5 -1.0</_>
        <_>9 8 1 5 2.0</_>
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
        <_>10 6 2 7 -1.0</_>
        <_>11 6 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 4 2 11 -1.0</_>
        <_>27 4 1 11 2.0</_>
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
        <_>32 12 6 1 -1.0</_>
        <_>35 12 3 1 2.0</_>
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
        <_>20 10 10 1 -1.0</_>
        <_>25 10 5 1 2.0</_>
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
        <_>14 8 10 7 -1.0</_>
        <_>19 8 5 7 2.0</_>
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
        <_>0 10 18 1 -1.0</_>
        <_>9 10 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 22 1 -1.0</_>
        <_>29 2 11 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 22 3 -1.0</_>
        <_>13 12 11 3 2.0</_>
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
        <_>4 12 1 2 -1.0</_>
        <_>4 13 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>36 10 1 6 -1.0</_>
        <_>36 13 1 3 2.0</_>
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
        <_>28 10 3 2 -1.0</_>
        <_>28 11 3 1 2.0</_>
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
        <_>12 8 3 6 -1.0</_>
        <_>12 11 3 3 2.0</_>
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
        <_>28 4 3 10 -1.0</_>
        <_>28 9 3 5 2.0</_>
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
        <_>12 12 5 2 -1.0</_>
        <_>12 13 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 6 7 6 -1.0</_>
        <_>28 9 7 3 2.0</_>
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
        <_>4 10 9 6 -1.0</_>
        <_>4 13 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 0 11 6 -1.0</_>
        <_>20 3 11 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 2 11 6 -1.0</_>
        <_>28 5 11 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 15 6 -1.0</_>
        <_>10 13 15 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 15 10 -1.0</_>
        <_>0 5 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 19 2 -1.0</_>
        <_>12 9 19 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 19 6 -1.0</_>
        <_>0 13 19 3 2.0</_>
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
        <_>0 4 21 10 -1.0</_>
        <_>0 9 21 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 25 2 -1.0</_>
        <_>4 15 25 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 25 10 -1.0</_>
        <_>14 7 25 5 2.0</_>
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
        <_>4 8 31 2 -1.0</_>
        <_>4 9 31 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 31 6 -1.0</_>
        <_>8 7 31 3 2.0</_>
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
        <_>4 4 33 6 -1.0</_>
        <_>4 7 33 3 2.0</_>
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
        <_>0 10 37 6 -1.0</_>
        <_>0 13 37 3 2.0</_>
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
        <_>12 4 3 3 -1.0</_>
        <_>13 4 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 4 3 3 -1.0</_>
        <_>31 4 1 3 3.0</_>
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
        <_>28 10 3 3 -1.0</_>
        <_>29 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 2 3 5 -1.0</_>
        <_>29 2 1 5 3.0</_>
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
        <_>22 2 3 7 -1.0</_>
        <_>23 2 1 7 3.0</_>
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
        <_>30 4 3 11 -1.0</_>
        <_>31 4 1 11 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 2 3 13 -1.0</_>
        <_>29 2 1 13 3.0</_>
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
        <_>22 12 9 1 -1.0</_>
        <_>25 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 9 3 -1.0</_>
        <_>19 4 3 3 3.0</_>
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
        <_>18 12 15 1 -1.0</_>
        <_>23 12 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 14 15 1 -1.0</_>
        <_>27 14 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 21 1 -1.0</_>
        <_>17 12 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 27 1 -1.0</_>
        <_>15 6 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 27 1 -1.0</_>
        <_>15 10 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 33 3 -1.0</_>
        <_>13 2 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 1 3 -1.0</_>
        <_>12 7 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>32 6 1 3 -1.0</_>
        <_>32 7 1 1 3.0</_>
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
        <_>30 6 3 3 -1.0</_>
        <_>30 7 3 1 3.0</_>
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
        <_>8 6 5 9 -1.0</_>
        <_>8 9 5 3 3.0</_>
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
        <_>12 8 7 3 -1.0</_>
        <_>12 9 7 1 3.0</_>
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
        <_>16 10 9 3 -1.0</_>
        <_>16 11 9 1 3.0</_>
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
        <_>22 0 11 15 -1.0</_>
        <_>22 5 11 5 3.0</_>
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
        <_>12 6 17 3 -1.0</_>
        <_>12 7 17 1 3.0</_>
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
        <_>12 6 23 9 -1.0</_>
        <_>12 9 23 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 29 3 -1.0</_>
        <_>10 3 29 1 3.0</_>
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
        <_>6 12 33 3 -1.0</_>
        <_>6 13 33 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 2 2 -1.0</_>
        <_>17 12 1 1 2.0</_>
        <_>16 13 1 1 2.0</_>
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
        <_>22 8 2 6 -1.0</_>
        <_>23 8 1 3 2.0</_>
        <_>22 11 1 3 2.0</_>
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
        <_>28 0 2 14 -1.0</_>
        <_>29 0 1 7 2.0</_>
        <_>28 7 1 7 2.0</_>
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
        <_>30 10 6 2 -1.0</_>
        <_>33 10 3 1 2.0</_>
        <_>30 11 3 1 2.0</_>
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
        <_>26 6 6 6 -1.0</_>
        <_>29 6 3 3 2.0</_>
        <_>26 9 3 3 2.0</_>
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
        <_>8 10 10 2 -1.0</_>
        <_>13 10 5 1 2.0</_>
        <_>8 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 10 2 -1.0</_>
        <_>19 10 5 1 2.0</_>
        <_>14 11 5 1 2.0</_>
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
        <_>6 10 14 2 -1.0</_>
        <_>13 10 7 1 2.0</_>
        <_>6 11 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 14 6 -1.0</_>
        <_>15 2 7 3 2.0</_>
        <_>8 5 7 3 2.0</_>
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
        <_>24 6 14 10 -1.0</_>
        <_>31 6 7 5 2.0</_>
        <_>24 11 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 18 10 -1.0</_>
        <_>9 4 9 5 2.0</_>
        <_>0 9 9 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 18 14 -1.0</_>
        <_>9 2 9 7 2.0</_>
        <_>0 9 9 7 2.0</_>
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
  </features>
</cascade>
</opencv_storage>
