<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9940618715824571</minHitRate>
    <maxFalseAlarm>0.5810481772840163</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>12</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode>
  </featureParams>
  <stageNum>10</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.1097171306610107</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 30 0.02680601179599762</internalNodes>
          <leafValues>-0.568867027759552 0.874815821647644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.00489844661206007</internalNodes>
          <leafValues>0.6306249499320984 -0.6811515688896179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.017713211476802826</internalNodes>
          <leafValues>0.7316845655441284 -0.47467041015625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.005103637930005789</internalNodes>
          <leafValues>-0.3939516544342041 0.6149718761444092</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.481277346611023</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 30 0.030863959342241287</internalNodes>
          <leafValues>-0.5243362784385681 0.801149845123291</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.0018903616582974792</internalNodes>
          <leafValues>-0.4686286449432373 0.5906582474708557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.0005627482896670699</internalNodes>
          <leafValues>-0.35900071263313293 0.7419755458831787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.028575502336025238</internalNodes>
          <leafValues>0.8264725208282471 -0.302478164434433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.014543145895004272</internalNodes>
          <leafValues>0.5244562029838562 -0.5329850316047668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.007074189372360706</internalNodes>
          <leafValues>0.5809536576271057 -0.394824743270874</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-0.929720401763916</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 59 -0.010834572836756706</internalNodes>
          <leafValues>0.5443528890609741 -0.5326073169708252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.04212634265422821</internalNodes>
          <leafValues>-0.37332966923713684 0.6221978068351746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.002458978909999132</internalNodes>
          <leafValues>0.5751954317092896 -0.33501914143562317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.010234920307993889</internalNodes>
          <leafValues>0.3943184018135071 -0.48019057512283325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.03657909855246544</internalNodes>
          <leafValues>0.7332935333251953 -0.28798574209213257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.010605521500110626</internalNodes>
          <leafValues>-0.2802303433418274 0.5930358171463013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.08131827414035797</internalNodes>
          <leafValues>-0.388132780790329 0.6433141231536865</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.2759169340133667</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 28 -0.018287070095539093</internalNodes>
          <leafValues>0.5269724726676941 -0.40655484795570374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.004817115142941475</internalNodes>
          <leafValues>0.6840412020683289 -0.27928560972213745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0027716171462088823</internalNodes>
          <leafValues>0.6015279293060303 -0.29950016736984253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 7.781038584653288e-05</internalNodes>
          <leafValues>-0.5972516536712646 0.3041522204875946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.019077157601714134</internalNodes>
          <leafValues>-0.294677197933197 0.6502704620361328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.013407253660261631</internalNodes>
          <leafValues>0.4724051356315613 -0.33217474818229675</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.3952627182006836</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 26 0.03031531721353531</internalNodes>
          <leafValues>-0.40060675144195557 0.552659809589386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.001998769585043192</internalNodes>
          <leafValues>-0.25744521617889404 0.6904860138893127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.0007950130966491997</internalNodes>
          <leafValues>-0.25233036279678345 0.6621735095977783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.014116439037024975</internalNodes>
          <leafValues>-0.4531577527523041 0.36238157749176025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.0033886015880852938</internalNodes>
          <leafValues>0.7110505104064941 -0.22450058162212372</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.003975539468228817</internalNodes>
          <leafValues>-0.49035653471946716 0.3559747040271759</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.036276064813137054</internalNodes>
          <leafValues>0.6273040771484375 -0.23136933147907257</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4318352937698364</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 31 0.001084920484572649</internalNodes>
          <leafValues>-0.3098914325237274 0.6045796275138855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.011975809931755066</internalNodes>
          <leafValues>-0.39146363735198975 0.36467060446739197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.003917144611477852</internalNodes>
          <leafValues>-0.27423474192619324 0.5150357484817505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.01788799650967121</internalNodes>
          <leafValues>-0.48837941884994507 0.30327966809272766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.24863755702972412</internalNodes>
          <leafValues>-0.3647836446762085 0.3819347620010376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0709645226597786</internalNodes>
          <leafValues>-0.25156813859939575 0.5423390865325928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.005430699326097965</internalNodes>
          <leafValues>0.2620798349380493 -0.5396199822425842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.01209939457476139</internalNodes>
          <leafValues>0.6310229301452637 -0.2228277176618576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.0036178892478346825</internalNodes>
          <leafValues>-0.18467365205287933 0.6626103520393372</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-0.9384409189224243</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 0.011316943913698196</internalNodes>
          <leafValues>-0.300968199968338 0.44965869188308716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.06766769289970398</internalNodes>
          <leafValues>-0.28729841113090515 0.6295962929725647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.0033950386568903923</internalNodes>
          <leafValues>0.4049922525882721 -0.34552422165870667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.03481578826904297</internalNodes>
          <leafValues>-0.9036742448806763 0.13825145363807678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.04729817435145378</internalNodes>
          <leafValues>0.13270843029022217 -0.7768768072128296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.01765754260122776</internalNodes>
          <leafValues>-0.3091554343700409 0.3972955346107483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.1840602159500122</internalNodes>
          <leafValues>-0.23760515451431274 0.553220808506012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.003592732362449169</internalNodes>
          <leafValues>0.47097688913345337 -0.23199361562728882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.011037668213248253</internalNodes>
          <leafValues>-0.6499934196472168 0.1710308939218521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.005745868198573589</internalNodes>
          <leafValues>0.5325815677642822 -0.21537931263446808</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.3767107725143433</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 30 0.07065977156162262</internalNodes>
          <leafValues>-0.23455438017845154 0.689946711063385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.01366795040667057</internalNodes>
          <leafValues>0.315076619386673 -0.4200909733772278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0016798196593299508</internalNodes>
          <leafValues>0.5409504771232605 -0.22207356989383698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0005784138338640332</internalNodes>
          <leafValues>0.1822511851787567 -0.7488294243812561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.00046463817125186324</internalNodes>
          <leafValues>-0.6775466203689575 0.1615241914987564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.0010650858748704195</internalNodes>
          <leafValues>-0.2278670221567154 0.5695732235908508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.005640712101012468</internalNodes>
          <leafValues>-0.21564123034477234 0.5171070098876953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.028612252324819565</internalNodes>
          <leafValues>0.5919583439826965 -0.1708741933107376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.01761256903409958</internalNodes>
          <leafValues>0.38241761922836304 -0.2912590801715851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.000839441956486553</internalNodes>
          <leafValues>0.13792107999324799 -0.7148483991622925</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2407373189926147</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 -0.0030855690129101276</internalNodes>
          <leafValues>0.4435165822505951 -0.28111571073532104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.003788173198699951</internalNodes>
          <leafValues>0.18674509227275848 -0.6346811652183533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0025101290084421635</internalNodes>
          <leafValues>-0.4064262807369232 0.3081872761249542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.00022041695774532855</internalNodes>
          <leafValues>-0.4836612343788147 0.2336476445198059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.013047922402620316</internalNodes>
          <leafValues>0.28731682896614075 -0.3853503465652466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.003120972542092204</internalNodes>
          <leafValues>-0.20533405244350433 0.5575474500656128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.000985599122941494</internalNodes>
          <leafValues>0.16902384161949158 -0.7384854555130005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.002755498979240656</internalNodes>
          <leafValues>0.30862662196159363 -0.3599313497543335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0037474106065928936</internalNodes>
          <leafValues>0.18399035930633545 -0.6551986932754517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.001185207860544324</internalNodes>
          <leafValues>-0.4403870403766632 0.22585755586624146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.0344085730612278</internalNodes>
          <leafValues>0.5403086543083191 -0.22709886729717255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.008096900768578053</internalNodes>
          <leafValues>-0.15947243571281433 0.6219618320465088</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2787225246429443</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 25 0.0447908490896225</internalNodes>
          <leafValues>-0.24904613196849823 0.5926611423492432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.0011454694904386997</internalNodes>
          <leafValues>-0.22326995432376862 0.47641852498054504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.0017898328369483352</internalNodes>
          <leafValues>-0.4115980267524719 0.2759937047958374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.031049100682139397</internalNodes>
          <leafValues>0.5175725817680359 -0.23590515553951263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0013803450856357813</internalNodes>
          <leafValues>-0.6863069534301758 0.17224889993667603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.0007878326578065753</internalNodes>
          <leafValues>0.1620657593011856 -0.6489380598068237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.04721992462873459</internalNodes>
          <leafValues>-0.2944023311138153 0.37588316202163696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.01737983338534832</internalNodes>
          <leafValues>-0.3395746648311615 0.3119935989379883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.003452214179560542</internalNodes>
          <leafValues>0.44882482290267944 -0.26377129554748535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.0018454660894349217</internalNodes>
          <leafValues>-0.20835447311401367 0.523817777633667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.0013259999686852098</internalNodes>
          <leafValues>0.7799785733222961 -0.11537908762693405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.003812369890511036</internalNodes>
          <leafValues>0.15361949801445007 -0.7048972249031067</leafValues>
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
        <_>22 10 2 5 -1.0</_>
        <_>23 10 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 8 2 7 -1.0</_>
        <_>29 8 1 7 2.0</_>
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
        <_>34 10 6 3 -1.0</_>
        <_>37 10 3 3 2.0</_>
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
        <_>26 8 14 7 -1.0</_>
        <_>33 8 7 7 2.0</_>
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
        <_>0 0 1 14 -1.0</_>
        <_>0 7 1 7 2.0</_>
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
        <_>6 6 7 6 -1.0</_>
        <_>6 9 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 7 6 -1.0</_>
        <_>4 13 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 13 6 -1.0</_>
        <_>16 13 13 3 2.0</_>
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
        <_>6 14 21 2 -1.0</_>
        <_>6 15 21 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 27 2 -1.0</_>
        <_>12 15 27 1 2.0</_>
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
        <_>4 8 31 2 -1.0</_>
        <_>4 9 31 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 31 10 -1.0</_>
        <_>8 5 31 5 2.0</_>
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
        <_>10 10 21 1 -1.0</_>
        <_>17 10 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 21 3 -1.0</_>
        <_>17 6 7 3 3.0</_>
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
        <_>12 6 13 3 -1.0</_>
        <_>12 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 13 3 -1.0</_>
        <_>8 13 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 17 3 -1.0</_>
        <_>16 13 17 1 3.0</_>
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
        <_>6 4 19 9 -1.0</_>
        <_>6 7 19 3 3.0</_>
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
        <_>10 12 23 3 -1.0</_>
        <_>10 13 23 1 3.0</_>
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
        <_>2 8 33 3 -1.0</_>
        <_>2 9 33 1 3.0</_>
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
