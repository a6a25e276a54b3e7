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
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.2050598859786987</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 203 -0.007555884309113026</internalNodes>
          <leafValues>0.3710441291332245 -0.24805493652820587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 0.18074370920658112</internalNodes>
          <leafValues>0.09968404471874237 -0.8797960877418518</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.006019646301865578</internalNodes>
          <leafValues>0.31712526082992554 -0.24637119472026825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.002732427790760994</internalNodes>
          <leafValues>0.3630361258983612 -0.18734745681285858</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.002651989459991455</internalNodes>
          <leafValues>0.4037889540195465 -0.14265771210193634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.00216427119448781</internalNodes>
          <leafValues>-0.14520764350891113 0.35866209864616394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.00315754022449255</internalNodes>
          <leafValues>-0.1672193706035614 0.2872042953968048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.0029443353414535522</internalNodes>
          <leafValues>0.28417837619781494 -0.1798320710659027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.027224794030189514</internalNodes>
          <leafValues>0.11490697413682938 -0.4230169653892517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.0005822214880026877</internalNodes>
          <leafValues>-0.15826697647571564 0.2782649099826813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.008996028453111649</internalNodes>
          <leafValues>0.47546207904815674 -0.09272804856300354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 -0.01148969680070877</internalNodes>
          <leafValues>0.3191230893135071 -0.11732129007577896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 0.021358802914619446</internalNodes>
          <leafValues>-0.09601211547851562 0.5366264581680298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.0008301946800202131</internalNodes>
          <leafValues>0.3276080787181854 -0.12485351413488388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.0004808313387911767</internalNodes>
          <leafValues>0.3610861897468567 -0.09961523860692978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.0003151693381369114</internalNodes>
          <leafValues>0.2643202245235443 -0.1356273591518402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.009381390176713467</internalNodes>
          <leafValues>0.2844054102897644 -0.12998411059379578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.003247491316869855</internalNodes>
          <leafValues>-0.11935033649206161 0.31858956813812256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.0023036228958517313</internalNodes>
          <leafValues>0.39345860481262207 -0.09033443033695221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.23710381984710693</internalNodes>
          <leafValues>-0.053534287959337234 0.5691974759101868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.0012874581152573228</internalNodes>
          <leafValues>0.10707560926675797 -0.3590027689933777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 0.020375635474920273</internalNodes>
          <leafValues>-0.08275246620178223 0.4971778392791748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 -0.01379228476434946</internalNodes>
          <leafValues>0.20639708638191223 -0.18350918591022491</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 -0.008071718737483025</internalNodes>
          <leafValues>0.2547084093093872 -0.13135305047035217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.005001754965633154</internalNodes>
          <leafValues>-0.13456809520721436 0.25747135281562805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 -0.013049853965640068</internalNodes>
          <leafValues>0.3552245795726776 -0.0929248258471489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.09579352289438248</internalNodes>
          <leafValues>0.27934885025024414 -0.12536649405956268</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2585885524749756</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 165 -0.0036776841152459383</internalNodes>
          <leafValues>0.412264347076416 -0.12570658326148987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.0022724957671016455</internalNodes>
          <leafValues>-0.1564510464668274 0.3206453323364258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.009657219052314758</internalNodes>
          <leafValues>0.3329311013221741 -0.14703834056854248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 0.03604390472173691</internalNodes>
          <leafValues>-0.07066135853528976 0.6127157211303711</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.004508516751229763</internalNodes>
          <leafValues>0.08612549304962158 -0.5395612716674805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.002146748825907707</internalNodes>
          <leafValues>0.3299267888069153 -0.13335128128528595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0005114087834954262</internalNodes>
          <leafValues>-0.7813993692398071 0.05601773038506508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.013496434316039085</internalNodes>
          <leafValues>0.24864140152931213 -0.1499166488647461</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.0019028822425752878</internalNodes>
          <leafValues>0.23074539005756378 -0.15980549156665802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.023535342887043953</internalNodes>
          <leafValues>0.4005591869354248 -0.08705892413854599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 0.031212475150823593</internalNodes>
          <leafValues>-0.06960910558700562 0.49648693203926086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.0020854021422564983</internalNodes>
          <leafValues>-0.12251130491495132 0.2952363193035126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.010131298564374447</internalNodes>
          <leafValues>0.2066650539636612 -0.17084074020385742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.036160908639431</internalNodes>
          <leafValues>-0.07459130883216858 0.4472138583660126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.02754601649940014</internalNodes>
          <leafValues>-0.39586007595062256 0.09550850838422775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.0013964365934953094</internalNodes>
          <leafValues>0.26725393533706665 -0.11987347155809402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.00455216970294714</internalNodes>
          <leafValues>0.2805284559726715 -0.10142882168292999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.014492570422589779</internalNodes>
          <leafValues>0.2524075210094452 -0.1195049062371254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.000482831965200603</internalNodes>
          <leafValues>0.208156019449234 -0.14446112513542175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -2.1211042621871457e-05</internalNodes>
          <leafValues>0.19438886642456055 -0.15607795119285583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00025568591081537306</internalNodes>
          <leafValues>0.07106368243694305 -0.42288586497306824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.0012745850253850222</internalNodes>
          <leafValues>-0.1187610775232315 0.22868932783603668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.002671028021723032</internalNodes>
          <leafValues>0.17896047234535217 -0.16408580541610718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.05402063578367233</internalNodes>
          <leafValues>0.05797325447201729 -0.5093264579772949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 8.572313527110964e-05</internalNodes>
          <leafValues>-0.24417294561862946 0.15749703347682953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0008669213857501745</internalNodes>
          <leafValues>0.05897729471325874 -0.42835479974746704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -5.6981542002176866e-05</internalNodes>
          <leafValues>0.17582762241363525 -0.1525309681892395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.09081223607063293</internalNodes>
          <leafValues>-0.7083383202552795 0.03713306039571762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.0103483647108078</internalNodes>
          <leafValues>0.2354593276977539 -0.11545781791210175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.001435892772860825</internalNodes>
          <leafValues>-0.19134938716888428 0.14538821578025818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 -0.09313827753067017</internalNodes>
          <leafValues>-0.8432844281196594 0.02986571565270424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.005031581036746502</internalNodes>
          <leafValues>-0.09733879566192627 0.2796335220336914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.010137882083654404</internalNodes>
          <leafValues>0.21902351081371307 -0.11988939344882965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.009178581647574902</internalNodes>
          <leafValues>-0.09659355878829956 0.26683109998703003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.06724144518375397</internalNodes>
          <leafValues>0.3041583001613617 -0.08973444253206253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.06977269053459167</internalNodes>
          <leafValues>0.22987133264541626 -0.1341395378112793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.011963353492319584</internalNodes>
          <leafValues>0.27105993032455444 -0.11369863897562027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.003178178798407316</internalNodes>
          <leafValues>-0.12909162044525146 0.2201184779405594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.21870824694633484</internalNodes>
          <leafValues>-0.7310803532600403 0.036992475390434265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.001509308349341154</internalNodes>
          <leafValues>-0.5399360656738281 0.040553390979766846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 0.06857147812843323</internalNodes>
          <leafValues>0.04148256778717041 -0.524996280670166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.0003168978728353977</internalNodes>
          <leafValues>0.26096242666244507 -0.10096714645624161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 0.00025575858308002353</internalNodes>
          <leafValues>-0.11528242379426956 0.24136853218078613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.0004856862360611558</internalNodes>
          <leafValues>0.04907669126987457 -0.5527751445770264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.0003677427885122597</internalNodes>
          <leafValues>0.24303440749645233 -0.10840611159801483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.0013871211558580399</internalNodes>
          <leafValues>0.3294573128223419 -0.07085787504911423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.03446396067738533</internalNodes>
          <leafValues>-0.4482698440551758 0.05678965896368027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.0010618292726576328</internalNodes>
          <leafValues>0.18557897210121155 -0.14274266362190247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.029064344242215157</internalNodes>
          <leafValues>-0.6000828146934509 0.04118329659104347</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3201507329940796</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 89 -0.008924968540668488</internalNodes>
          <leafValues>0.14083440601825714 -0.4285482168197632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.004765041172504425</internalNodes>
          <leafValues>0.40391892194747925 -0.13109643757343292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.003699627937749028</internalNodes>
          <leafValues>0.2090567797422409 -0.21024152636528015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.018545717000961304</internalNodes>
          <leafValues>0.2768964469432831 -0.1312800496816635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 0.013766256161034107</internalNodes>
          <leafValues>-0.10943205654621124 0.4046001434326172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 0.0027754732873290777</internalNodes>
          <leafValues>0.07171402871608734 -0.4777565002441406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.0056461151689291</internalNodes>
          <leafValues>0.6172898411750793 -0.05257328599691391</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 0.0014711939729750156</internalNodes>
          <leafValues>-0.10283879190683365 0.3110462427139282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.0035088711883872747</internalNodes>
          <leafValues>0.35817185044288635 -0.08783569186925888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 0.006276683881878853</internalNodes>
          <leafValues>-0.07702033966779709 0.3559616804122925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.01997406594455242</internalNodes>
          <leafValues>0.365310400724411 -0.07612363994121552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 0.038508377969264984</internalNodes>
          <leafValues>0.06321021169424057 -0.4731772541999817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.006910076830536127</internalNodes>
          <leafValues>0.2082749456167221 -0.13719001412391663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.0078012230806052685</internalNodes>
          <leafValues>-0.06087924912571907 0.4389457404613495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0013268864713609219</internalNodes>
          <leafValues>0.06684695184230804 -0.45233938097953796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.002974290866404772</internalNodes>
          <leafValues>0.27212920784950256 -0.10538311302661896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.0032354940194636583</internalNodes>
          <leafValues>0.1837679147720337 -0.13409169018268585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.02075900137424469</internalNodes>
          <leafValues>0.24941475689411163 -0.10540566593408585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.08739587664604187</internalNodes>
          <leafValues>-0.6942358016967773 0.03682464361190796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 0.031474582850933075</internalNodes>
          <leafValues>-0.06530417501926422 0.4137400686740875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.0133859533816576</internalNodes>
          <leafValues>0.3315521776676178 -0.10609070956707001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.007006504572927952</internalNodes>
          <leafValues>0.21685022115707397 -0.11379557102918625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.02413877099752426</internalNodes>
          <leafValues>0.22192060947418213 -0.11730414628982544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 0.009071707725524902</internalNodes>
          <leafValues>-0.08711812645196915 0.2754676640033722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.0009060603333637118</internalNodes>
          <leafValues>0.22505536675453186 -0.10475775599479675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 0.002329327166080475</internalNodes>
          <leafValues>-0.08211331814527512 0.28746530413627625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.00023918379156384617</internalNodes>
          <leafValues>-0.4256727993488312 0.06066276133060455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.006395016796886921</internalNodes>
          <leafValues>0.16407987475395203 -0.14602592587471008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.0022192574106156826</internalNodes>
          <leafValues>0.2554592490196228 -0.09644870460033417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.02989278733730316</internalNodes>
          <leafValues>0.03442581743001938 -0.7443410754203796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.45334720611572266</internalNodes>
          <leafValues>-0.9617487788200378 0.019172435626387596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.035041071474552155</internalNodes>
          <leafValues>-0.45725542306900024 0.04491635784506798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0006526203360408545</internalNodes>
          <leafValues>-0.3949539065361023 0.05758034065365791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.0004742974415421486</internalNodes>
          <leafValues>0.1843259334564209 -0.12438494712114334</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.003946696873754263</internalNodes>
          <leafValues>-0.1208643689751625 0.19349703192710876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.408071905374527</internalNodes>
          <leafValues>0.6198791861534119 -0.040959615260362625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.020541058853268623</internalNodes>
          <leafValues>0.5530187487602234 -0.04062114655971527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 -0.03740530461072922</internalNodes>
          <leafValues>-0.3252493441104889 0.07823313772678375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.0018864978337660432</internalNodes>
          <leafValues>0.21504169702529907 -0.11487418413162231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.003140064189210534</internalNodes>
          <leafValues>-0.08585426956415176 0.29968398809432983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.09071005880832672</internalNodes>
          <leafValues>-0.5100172758102417 0.04822912439703941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.002253107726573944</internalNodes>
          <leafValues>0.21577443182468414 -0.10291548818349838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.05739309638738632</internalNodes>
          <leafValues>0.028283577412366867 -0.8135948777198792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.007882842794060707</internalNodes>
          <leafValues>0.27428242564201355 -0.08517082035541534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.03499745950102806</internalNodes>
          <leafValues>0.03006533347070217 -0.8302015066146851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.0005693620769307017</internalNodes>
          <leafValues>-0.12329327315092087 0.17268161475658417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00021356085198931396</internalNodes>
          <leafValues>0.05957318842411041 -0.3687496483325958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0021318839862942696</internalNodes>
          <leafValues>0.11718832701444626 -0.1720397025346756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 0.010124584659934044</internalNodes>
          <leafValues>-0.0992480218410492 0.2272139936685562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 0.09831589460372925</internalNodes>
          <leafValues>0.03926697373390198 -0.5642887949943542</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1838788986206055</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 12 0.00259758229367435</internalNodes>
          <leafValues>-0.16721659898757935 0.2571890354156494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.0067587960511446</internalNodes>
          <leafValues>0.13836036622524261 -0.28347519040107727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.011897807940840721</internalNodes>
          <leafValues>-0.11713685095310211 0.31129440665245056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.013113712891936302</internalNodes>
          <leafValues>0.2915380299091339 -0.1308814287185669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 0.0070304591208696365</internalNodes>
          <leafValues>-0.13340416550636292 0.2608894407749176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 -0.019373826682567596</internalNodes>
          <leafValues>-0.5701388716697693 0.05224335193634033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.0054155439138412476</internalNodes>
          <leafValues>0.053929705172777176 -0.5159589648246765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.001581619493663311</internalNodes>
          <leafValues>-0.07727225869894028 0.35809358954429626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.014375154860317707</internalNodes>
          <leafValues>0.38795390725135803 -0.06246686354279518</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.0009625055245123804</internalNodes>
          <leafValues>0.2673017084598541 -0.09838710725307465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.014299064874649048</internalNodes>
          <leafValues>0.24636925756931305 -0.10507841408252716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.06261905282735825</internalNodes>
          <leafValues>-0.7307820916175842 0.033921610563993454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.007672897540032864</internalNodes>
          <leafValues>0.2510659694671631 -0.10304058343172073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 2.819080327753909e-05</internalNodes>
          <leafValues>-0.20400449633598328 0.12882788479328156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 0.043046776205301285</internalNodes>
          <leafValues>-0.06008153408765793 0.3900485634803772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.0009431592770852149</internalNodes>
          <leafValues>0.2151643931865692 -0.11029210686683655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.0008035062346607447</internalNodes>
          <leafValues>-0.6595209240913391 0.0402817465364933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.001602912787348032</internalNodes>
          <leafValues>0.21069549024105072 -0.11574418097734451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.004570416174829006</internalNodes>
          <leafValues>-0.04703300818800926 0.4877466559410095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.015650609508156776</internalNodes>
          <leafValues>0.26837462186813354 -0.08117698132991791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 -0.015396693721413612</internalNodes>
          <leafValues>0.20917145907878876 -0.1251893788576126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.17465776205062866</internalNodes>
          <leafValues>-0.728502094745636 0.03765394166111946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.009221715852618217</internalNodes>
          <leafValues>-0.5208640694618225 0.03717295825481415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -2.6615702154231258e-05</internalNodes>
          <leafValues>0.1278337687253952 -0.20061606168746948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.1583254039287567</internalNodes>
          <leafValues>-0.06253471225500107 0.38389626145362854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.005483499728143215</internalNodes>
          <leafValues>0.059821873903274536 -0.3996710181236267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.001669163815677166</internalNodes>
          <leafValues>-0.05187513679265976 0.4653457999229431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 -0.010056090541183949</internalNodes>
          <leafValues>-0.6476099491119385 0.03898804634809494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.0026459679938852787</internalNodes>
          <leafValues>0.2585296928882599 -0.09220010042190552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.08352412283420563</internalNodes>
          <leafValues>-0.3552844822406769 0.06478144973516464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.051207996904850006</internalNodes>
          <leafValues>-0.632944643497467 0.03698088973760605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.0010222052223980427</internalNodes>
          <leafValues>0.21523398160934448 -0.11963832378387451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.005739161744713783</internalNodes>
          <leafValues>-0.11921688169240952 0.19093018770217896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -0.0037314584478735924</internalNodes>
          <leafValues>0.18715141713619232 -0.11441712826490402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.005138881038874388</internalNodes>
          <leafValues>0.2647894322872162 -0.09743422269821167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.004082713276147842</internalNodes>
          <leafValues>-0.0843377411365509 0.2838141620159149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0019935332238674164</internalNodes>
          <leafValues>0.2417684644460678 -0.09468944370746613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.030919168144464493</internalNodes>
          <leafValues>0.1886988878250122 -0.12428315728902817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.026373913511633873</internalNodes>
          <leafValues>-0.06615132838487625 0.32815343141555786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 0.006025305017828941</internalNodes>
          <leafValues>0.04132876545190811 -0.5643309950828552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.004297095816582441</internalNodes>
          <leafValues>0.22746941447257996 -0.10627267509698868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.00819380022585392</internalNodes>
          <leafValues>0.2676393389701843 -0.08130282163619995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.0006109497626312077</internalNodes>
          <leafValues>-0.2804844379425049 0.07901522517204285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.0026956526562571526</internalNodes>
          <leafValues>0.17840729653835297 -0.1291366070508957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.00578178558498621</internalNodes>
          <leafValues>0.22886420786380768 -0.09528330713510513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 0.06472930312156677</internalNodes>
          <leafValues>0.05157675966620445 -0.4280148446559906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.001994965597987175</internalNodes>
          <leafValues>-0.2730727791786194 0.08421148359775543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.07518750429153442</internalNodes>
          <leafValues>0.026243560016155243 -0.7682420611381531</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.019162919372320175</internalNodes>
          <leafValues>0.036899421364068985 -0.5004290342330933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.0999099612236023</internalNodes>
          <leafValues>0.029256023466587067 -0.5754436254501343</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2393382787704468</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 201 -0.00992671400308609</internalNodes>
          <leafValues>0.26833105087280273 -0.16893038153648376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.043751735240221024</internalNodes>
          <leafValues>0.4309414029121399 -0.0777856633067131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.017610609531402588</internalNodes>
          <leafValues>0.07686925679445267 -0.5083856582641602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.027430381625890732</internalNodes>
          <leafValues>0.48805198073387146 -0.08755142986774445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.0031196086201816797</internalNodes>
          <leafValues>0.43992549180984497 -0.07502391189336777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.0015342624392360449</internalNodes>
          <leafValues>-0.10631202906370163 0.2890223562717438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.0015761475078761578</internalNodes>
          <leafValues>0.22462719678878784 -0.13829879462718964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.00043726302101276815</internalNodes>
          <leafValues>0.054411329329013824 -0.5526319742202759</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.0038974490016698837</internalNodes>
          <leafValues>-0.14534255862236023 0.18224363029003143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.04794030636548996</internalNodes>
          <leafValues>-0.03913155943155289 0.6475841403007507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.0007077257614582777</internalNodes>
          <leafValues>-0.6932795643806458 0.041981182992458344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.0009646526887081563</internalNodes>
          <leafValues>0.18294507265090942 -0.14292936027050018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.006315983831882477</internalNodes>
          <leafValues>0.19217614829540253 -0.12732842564582825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.0011752403806895018</internalNodes>
          <leafValues>-0.08644605427980423 0.27524054050445557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.001983023714274168</internalNodes>
          <leafValues>0.3241760730743408 -0.10511158406734467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 -0.007762132212519646</internalNodes>
          <leafValues>0.2576211094856262 -0.09270349144935608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.0031446395441889763</internalNodes>
          <leafValues>0.06453905254602432 -0.41082900762557983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 0.0011516774538904428</internalNodes>
          <leafValues>-0.09692774713039398 0.2449316829442978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.010090135037899017</internalNodes>
          <leafValues>-0.08167004585266113 0.26800140738487244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.0032632998190820217</internalNodes>
          <leafValues>0.16390378773212433 -0.12934477627277374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 -0.2428862750530243</internalNodes>
          <leafValues>-0.5856917500495911 0.035171348601579666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.006024762522429228</internalNodes>
          <leafValues>0.1502065360546112 -0.14641161262989044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.00524367019534111</internalNodes>
          <leafValues>0.1901715248823166 -0.1496221125125885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0034886179491877556</internalNodes>
          <leafValues>0.04885116219520569 -0.47002583742141724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.0035729550290852785</internalNodes>
          <leafValues>0.24964368343353271 -0.09132329374551773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.002471271436661482</internalNodes>
          <leafValues>-0.08675729483366013 0.24991296231746674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.02412416599690914</internalNodes>
          <leafValues>0.2570338547229767 -0.08479763567447662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.04004848375916481</internalNodes>
          <leafValues>0.048127181828022 -0.46413493156433105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 0.0015848531620576978</internalNodes>
          <leafValues>-0.09995303303003311 0.2276189774274826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.016985449939966202</internalNodes>
          <leafValues>-0.06332869827747345 0.3576173782348633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.04345922917127609</internalNodes>
          <leafValues>0.043977949768304825 -0.49719351530075073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -4.884484951617196e-05</internalNodes>
          <leafValues>0.15402063727378845 -0.14673066139221191</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.015396643429994583</internalNodes>
          <leafValues>0.2737421691417694 -0.07819382101297379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.014720297418534756</internalNodes>
          <leafValues>0.4045559763908386 -0.04861827939748764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.001669163815677166</internalNodes>
          <leafValues>-0.046833548694849014 0.4261384904384613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.218479186296463</internalNodes>
          <leafValues>-0.03939378634095192 0.46734899282455444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.052224673330783844</internalNodes>
          <leafValues>-0.7776556015014648 0.0291148591786623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.0052690207958221436</internalNodes>
          <leafValues>0.1463979035615921 -0.14291463792324066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.015762140974402428</internalNodes>
          <leafValues>0.21878059208393097 -0.10239066183567047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 0.09939132630825043</internalNodes>
          <leafValues>0.0286676287651062 -0.7097102403640747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.0008240258321166039</internalNodes>
          <leafValues>0.21449001133441925 -0.09682045131921768</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0004651753406506032</internalNodes>
          <leafValues>0.04161680489778519 -0.4978950321674347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.0003706280840560794</internalNodes>
          <leafValues>-0.14634740352630615 0.13888539373874664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 0.057606928050518036</internalNodes>
          <leafValues>0.05885836482048035 -0.3850727379322052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.004407726228237152</internalNodes>
          <leafValues>0.4689682722091675 -0.042438406497240067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 -0.12525664269924164</internalNodes>
          <leafValues>-0.5897623300552368 0.03527291491627693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.00020785706874448806</internalNodes>
          <leafValues>0.1417301595211029 -0.15607507526874542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.0005209760274738073</internalNodes>
          <leafValues>0.03189268335700035 -0.5805730819702148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.000864603032823652</internalNodes>
          <leafValues>-0.07623700052499771 0.2641325294971466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.12449376285076141</internalNodes>
          <leafValues>0.05355327948927879 -0.3862876296043396</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.243289828300476</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 128 0.21092623472213745</internalNodes>
          <leafValues>-0.09610149264335632 0.46583637595176697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.02079816721379757</internalNodes>
          <leafValues>-0.0873870998620987 0.3635561466217041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.0003700090746860951</internalNodes>
          <leafValues>0.1485683172941208 -0.20240998268127441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.013181445188820362</internalNodes>
          <leafValues>0.2556009292602539 -0.10957308113574982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.008316749706864357</internalNodes>
          <leafValues>-0.14068001508712769 0.2073340266942978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.0367162749171257</internalNodes>
          <leafValues>0.5171056985855103 -0.04710903391242027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.00037650938611477613</internalNodes>
          <leafValues>0.06724552065134048 -0.3927338719367981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.032162364572286606</internalNodes>
          <leafValues>0.3080708980560303 -0.08901718258857727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 -0.000593955279327929</internalNodes>
          <leafValues>0.11081831157207489 -0.2309333235025406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.009962009266018867</internalNodes>
          <leafValues>0.22470161318778992 -0.11476235836744308</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.0009264264954254031</internalNodes>
          <leafValues>0.17481814324855804 -0.13538627326488495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.02439054101705551</internalNodes>
          <leafValues>0.2347145825624466 -0.1214958131313324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.005543370731174946</internalNodes>
          <leafValues>-0.3663043677806854 0.07180576026439667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.023695599287748337</internalNodes>
          <leafValues>-0.3319021165370941 0.0655236691236496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.00215916451998055</internalNodes>
          <leafValues>-0.13112671673297882 0.1789976805448532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0025075168814510107</internalNodes>
          <leafValues>0.25658953189849854 -0.10885967314243317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.0480055958032608</internalNodes>
          <leafValues>0.2729813754558563 -0.08140496909618378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0010890720877796412</internalNodes>
          <leafValues>0.07331161201000214 -0.33579912781715393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.006382444873452187</internalNodes>
          <leafValues>0.19734929502010345 -0.11677654087543488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.0006471048691309988</internalNodes>
          <leafValues>0.15551970899105072 -0.14487870037555695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.000579782878048718</internalNodes>
          <leafValues>-0.12141989171504974 0.16665180027484894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.0018038167618215084</internalNodes>
          <leafValues>-0.1435070037841797 0.14785799384117126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.0011643056059256196</internalNodes>
          <leafValues>-0.4043637216091156 0.05201214924454689</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.011206645518541336</internalNodes>
          <leafValues>0.2003587931394577 -0.10437456518411636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.0005524579901248217</internalNodes>
          <leafValues>-0.1392105519771576 0.15459804236888885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.18798701465129852</internalNodes>
          <leafValues>0.02607717178761959 -0.8127569556236267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.0018934174440801144</internalNodes>
          <leafValues>0.22164426743984222 -0.09510038048028946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.20345214009284973</internalNodes>
          <leafValues>-0.4990691542625427 0.048446934670209885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 0.00915452279150486</internalNodes>
          <leafValues>-0.09561305493116379 0.23775380849838257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.020969662815332413</internalNodes>
          <leafValues>0.3067096173763275 -0.06666334718465805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.0018975469283759594</internalNodes>
          <leafValues>0.1999375820159912 -0.1006925106048584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.02018965408205986</internalNodes>
          <leafValues>0.250080406665802 -0.0783306136727333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.014148790389299393</internalNodes>
          <leafValues>0.06339231133460999 -0.30439096689224243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.11124736815690994</internalNodes>
          <leafValues>-0.4375930726528168 0.044979024678468704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.10538776218891144</internalNodes>
          <leafValues>-0.52985018491745 0.032488979399204254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.015099937096238136</internalNodes>
          <leafValues>-0.06879816949367523 0.2806600332260132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.0018263091333210468</internalNodes>
          <leafValues>-0.4165138304233551 0.04503059759736061</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.00021086819469928741</internalNodes>
          <leafValues>0.1385296732187271 -0.129275843501091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.0066613610833883286</internalNodes>
          <leafValues>-0.06727848201990128 0.2779858708381653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.01665922999382019</internalNodes>
          <leafValues>-0.4187272787094116 0.045863524079322815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.01155561488121748</internalNodes>
          <leafValues>-0.5876720547676086 0.027838392183184624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.010629147291183472</internalNodes>
          <leafValues>0.2817155420780182 -0.06596828252077103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 0.04772082343697548</internalNodes>
          <leafValues>-0.04775456339120865 0.40231597423553467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.032436855137348175</internalNodes>
          <leafValues>0.21653753519058228 -0.08996836096048355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -4.44667530246079e-05</internalNodes>
          <leafValues>0.1510586440563202 -0.12258650362491608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 -0.03868292272090912</internalNodes>
          <leafValues>0.1890442669391632 -0.09220188111066818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.0033511477522552013</internalNodes>
          <leafValues>0.15510988235473633 -0.1409517079591751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.005685753189027309</internalNodes>
          <leafValues>-0.10037077218294144 0.19613806903362274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.046798914670944214</internalNodes>
          <leafValues>0.23041905462741852 -0.09251382201910019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0006111129187047482</internalNodes>
          <leafValues>-0.38283443450927734 0.05191688612103462</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.212030053138733</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 195 -0.001663824776187539</internalNodes>
          <leafValues>0.19974493980407715 -0.22285005450248718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.028363265097141266</internalNodes>
          <leafValues>0.29781800508499146 -0.10089124739170074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.0196642205119133</internalNodes>
          <leafValues>0.09352774918079376 -0.30740824341773987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 0.0456862673163414</internalNodes>
          <leafValues>-0.06051994115114212 0.49501582980155945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.007195787504315376</internalNodes>
          <leafValues>0.1766132414340973 -0.157950296998024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.00038211530772969127</internalNodes>
          <leafValues>-0.3478899598121643 0.07743248343467712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.018672756850719452</internalNodes>
          <leafValues>0.25177446007728577 -0.10184717178344727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.013830505311489105</internalNodes>
          <leafValues>-0.1159900352358818 0.24258792400360107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 -0.0012003739830106497</internalNodes>
          <leafValues>0.22138458490371704 -0.10166732221841812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 -0.004236924462020397</internalNodes>
          <leafValues>0.28733763098716736 -0.07431332021951675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 0.024021759629249573</internalNodes>
          <leafValues>-0.04390155151486397 0.48456478118896484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0009597440366633236</internalNodes>
          <leafValues>0.04915978014469147 -0.5031960606575012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.005799395032227039</internalNodes>
          <leafValues>0.2462136149406433 -0.08956924825906754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.002072196453809738</internalNodes>
          <leafValues>-0.13511864840984344 0.14746077358722687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0006203659577295184</internalNodes>
          <leafValues>0.05520886555314064 -0.38646194338798523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0007658768445253372</internalNodes>
          <leafValues>0.15960778295993805 -0.12242576479911804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.005066682584583759</internalNodes>
          <leafValues>-0.12343582510948181 0.17023679614067078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.0032257165294140577</internalNodes>
          <leafValues>0.0687737911939621 -0.3170843720436096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.02284478023648262</internalNodes>
          <leafValues>0.3314456641674042 -0.06365685909986496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.014628171920776367</internalNodes>
          <leafValues>0.27193155884742737 -0.08727999031543732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.005129803903400898</internalNodes>
          <leafValues>0.21031972765922546 -0.1153152734041214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.06488088518381119</internalNodes>
          <leafValues>0.04331061989068985 -0.5166583061218262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.007173533551394939</internalNodes>
          <leafValues>0.05170309916138649 -0.4102407395839691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.0006635180325247347</internalNodes>
          <leafValues>0.21021580696105957 -0.09926711022853851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 0.002194859553128481</internalNodes>
          <leafValues>-0.06879927217960358 0.2931729555130005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.00042066321475431323</internalNodes>
          <leafValues>0.18702861666679382 -0.12947455048561096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.00040778436232358217</internalNodes>
          <leafValues>0.07362417876720428 -0.26242581009864807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.2537959814071655</internalNodes>
          <leafValues>-0.032497696578502655 0.6207559108734131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.0025520273484289646</internalNodes>
          <leafValues>-0.07136732339859009 0.27231600880622864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0009636622853577137</internalNodes>
          <leafValues>-0.29220297932624817 0.06660851836204529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.00039928758633323014</internalNodes>
          <leafValues>0.15526428818702698 -0.13014979660511017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.021700840443372726</internalNodes>
          <leafValues>0.047462958842515945 -0.4159548580646515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.0018033660016953945</internalNodes>
          <leafValues>0.23028527200222015 -0.08675382286310196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 -0.14273592829704285</internalNodes>
          <leafValues>0.2783295810222626 -0.06664110720157623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.00023069974849931896</internalNodes>
          <leafValues>0.0872606560587883 -0.24223698675632477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.0026050973683595657</internalNodes>
          <leafValues>0.20610108971595764 -0.09806548804044724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.004648708738386631</internalNodes>
          <leafValues>-0.09332296252250671 0.2119581550359726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.009912397712469101</internalNodes>
          <leafValues>0.1774221956729889 -0.10549738258123398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.01048075221478939</internalNodes>
          <leafValues>-0.35800012946128845 0.05193096399307251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.008220061659812927</internalNodes>
          <leafValues>0.19543831050395966 -0.09921523183584213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0014987242175266147</internalNodes>
          <leafValues>-0.4859279990196228 0.03843999281525612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.016233516857028008</internalNodes>
          <leafValues>0.023936137557029724 -0.717475414276123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.032170481979846954</internalNodes>
          <leafValues>-0.4103614091873169 0.04127711430191994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.009558402001857758</internalNodes>
          <leafValues>0.19140952825546265 -0.09357426315546036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.011487184092402458</internalNodes>
          <leafValues>0.16938206553459167 -0.10541391372680664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.002733940724283457</internalNodes>
          <leafValues>0.17611944675445557 -0.09987770766019821</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.0006266683340072632</internalNodes>
          <leafValues>0.24806126952171326 -0.06910181045532227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.0010330667719244957</internalNodes>
          <leafValues>0.18881838023662567 -0.09573263674974442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.011989881284534931</internalNodes>
          <leafValues>-0.08117890357971191 0.21475298702716827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.0010001580230891705</internalNodes>
          <leafValues>-0.7540236115455627 0.023523589596152306</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2281324863433838</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 221 -0.01788562536239624</internalNodes>
          <leafValues>0.24006013572216034 -0.17336463928222656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.0002260096080135554</internalNodes>
          <leafValues>0.08686299622058868 -0.3998038172721863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 0.05928797274827957</internalNodes>
          <leafValues>-0.05766908451914787 0.5518134236335754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.005395273212343454</internalNodes>
          <leafValues>-0.13005448877811432 0.20422492921352386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.026443738490343094</internalNodes>
          <leafValues>-0.0693274512887001 0.3540056645870209</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.008834869600832462</internalNodes>
          <leafValues>0.16803626716136932 -0.14329488575458527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.0005020020762458444</internalNodes>
          <leafValues>-0.13100789487361908 0.19398760795593262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.0003808382898569107</internalNodes>
          <leafValues>-0.4297173023223877 0.05276026949286461</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 0.06844083964824677</internalNodes>
          <leafValues>0.034917522221803665 -0.590485155582428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.0037033935077488422</internalNodes>
          <leafValues>-0.06421435624361038 0.32873234152793884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.0011275855358690023</internalNodes>
          <leafValues>0.2256374955177307 -0.09480985254049301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 0.08197249472141266</internalNodes>
          <leafValues>0.028819438070058823 -0.7211146354675293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.0187786053866148</internalNodes>
          <leafValues>-0.03974523767828941 0.6865234971046448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.007549725938588381</internalNodes>
          <leafValues>0.05331500619649887 -0.4599790871143341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.08327105641365051</internalNodes>
          <leafValues>-0.5375564694404602 0.03390897437930107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 -0.022247042506933212</internalNodes>
          <leafValues>-0.4255574643611908 0.04539772868156433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 -0.01620139554142952</internalNodes>
          <leafValues>0.2178383767604828 -0.09549181908369064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 0.005774048622697592</internalNodes>
          <leafValues>-0.1106649711728096 0.18522736430168152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 0.0012710889568552375</internalNodes>
          <leafValues>0.06428839266300201 -0.32515206933021545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.010119854472577572</internalNodes>
          <leafValues>0.24299176037311554 -0.0850842222571373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.07698526233434677</internalNodes>
          <leafValues>-0.6004059314727783 0.036765147000551224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0011836622143164277</internalNodes>
          <leafValues>0.14368093013763428 -0.1408410221338272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0014558474067598581</internalNodes>
          <leafValues>-0.6217125654220581 0.03233720362186432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0014219018630683422</internalNodes>
          <leafValues>0.18989498913288116 -0.1116490513086319</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.02211010828614235</internalNodes>
          <leafValues>0.2997530698776245 -0.06197104603052139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.05351049453020096</internalNodes>
          <leafValues>-0.7261999249458313 0.02693893387913704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.0009531232062727213</internalNodes>
          <leafValues>0.127210333943367 -0.1415945440530777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.004391836933791637</internalNodes>
          <leafValues>0.18645022809505463 -0.1419045776128769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.011966312304139137</internalNodes>
          <leafValues>-0.10169286280870438 0.19024008512496948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.0627562627196312</internalNodes>
          <leafValues>-0.6439453959465027 0.03118033893406391</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.00027141260216012597</internalNodes>
          <leafValues>0.10471127927303314 -0.17916324734687805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.00025741540594026446</internalNodes>
          <leafValues>-0.4114828407764435 0.04695437476038933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.0011538481339812279</internalNodes>
          <leafValues>-0.07570856809616089 0.24566279351711273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.00044001758215017617</internalNodes>
          <leafValues>-0.11790730059146881 0.16650201380252838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.006115876138210297</internalNodes>
          <leafValues>-0.5437368750572205 0.03478514775633812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 -0.00020144114387221634</internalNodes>
          <leafValues>0.14268216490745544 -0.12062940746545792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.04540909826755524</internalNodes>
          <leafValues>-0.5330138206481934 0.03293825313448906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.012060648761689663</internalNodes>
          <leafValues>0.02343118004500866 -0.67018061876297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.0015092926332727075</internalNodes>
          <leafValues>-0.13044025003910065 0.12649692595005035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0008925921283662319</internalNodes>
          <leafValues>0.06636720150709152 -0.33377811312675476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0032905328553169966</internalNodes>
          <leafValues>-0.0895465835928917 0.19688645005226135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.0423584021627903</internalNodes>
          <leafValues>-0.5883420705795288 0.030983511358499527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.0037311427295207977</internalNodes>
          <leafValues>0.14418098330497742 -0.11718162894248962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.003017087932676077</internalNodes>
          <leafValues>-0.10620340704917908 0.1983586847782135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.0006654211902059615</internalNodes>
          <leafValues>0.1437913030385971 -0.13145875930786133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.029595403000712395</internalNodes>
          <leafValues>0.28660067915916443 -0.06368440389633179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.0018243775703012943</internalNodes>
          <leafValues>0.21602115035057068 -0.08232174813747406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.0010609040036797523</internalNodes>
          <leafValues>0.1505534052848816 -0.11395518481731415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.0005977462278679013</internalNodes>
          <leafValues>-0.1805686056613922 0.1030479148030281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.0005197667051106691</internalNodes>
          <leafValues>0.04823750630021095 -0.3238265812397003</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.4178715944290161</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 -0.007187516428530216</internalNodes>
          <leafValues>0.26043039560317993 -0.1731415092945099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.0050964029505848885</internalNodes>
          <leafValues>0.09105479717254639 -0.3638983964920044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.013194486498832703</internalNodes>
          <leafValues>0.1725183129310608 -0.16635443270206451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.024017998948693275</internalNodes>
          <leafValues>0.3140560984611511 -0.0861072763800621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.03521715849637985</internalNodes>
          <leafValues>0.39100849628448486 -0.06241578981280327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.00554139306768775</internalNodes>
          <leafValues>-0.11168157309293747 0.2201787829399109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.005120854824781418</internalNodes>
          <leafValues>-0.5871427655220032 0.04457290470600128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.0009015373652800918</internalNodes>
          <leafValues>0.19019867479801178 -0.13035456836223602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.017068050801753998</internalNodes>
          <leafValues>0.2405443787574768 -0.10487698018550873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 0.009904436767101288</internalNodes>
          <leafValues>-0.09217355400323868 0.25380757451057434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.0041967350989580154</internalNodes>
          <leafValues>0.0807538852095604 -0.3253064453601837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 0.013850951567292213</internalNodes>
          <leafValues>-0.07350620627403259 0.3567352294921875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 0.028403379023075104</internalNodes>
          <leafValues>-0.06192251667380333 0.4013723134994507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 0.009435050189495087</internalNodes>
          <leafValues>0.040340159088373184 -0.6519216299057007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.009350864216685295</internalNodes>
          <leafValues>0.23539401590824127 -0.09823824465274811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.03216760233044624</internalNodes>
          <leafValues>0.04547107592225075 -0.5384219288825989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.046987779438495636</internalNodes>
          <leafValues>0.03275120258331299 -0.5321871042251587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 -0.025522176176309586</internalNodes>
          <leafValues>0.3191366195678711 -0.06840355694293976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 0.03379247710108757</internalNodes>
          <leafValues>0.038150906562805176 -0.5521734952926636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.006161688826978207</internalNodes>
          <leafValues>0.1834644228219986 -0.11524014919996262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0008201516466215253</internalNodes>
          <leafValues>-0.28801217675209045 0.06564885377883911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.0015979064628481865</internalNodes>
          <leafValues>0.14302697777748108 -0.1332949846982956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.015877284109592438</internalNodes>
          <leafValues>-0.08392146229743958 0.2352435141801834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 -0.004587648436427116</internalNodes>
          <leafValues>0.15845350921154022 -0.15477994084358215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.009524041786789894</internalNodes>
          <leafValues>-0.11259064823389053 0.1925646811723709</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.001139952801167965</internalNodes>
          <leafValues>0.1458858847618103 -0.1393851488828659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.002885709749534726</internalNodes>
          <leafValues>0.06456653028726578 -0.2879348397254944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.0018192192073911428</internalNodes>
          <leafValues>0.20089653134346008 -0.08924423158168793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.010690352879464626</internalNodes>
          <leafValues>0.03719247132539749 -0.5024040341377258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0022095730528235435</internalNodes>
          <leafValues>0.0287170447409153 -0.5446805357933044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0015775214415043592</internalNodes>
          <leafValues>-0.058908719569444656 0.30377256870269775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 0.0027099575381726027</internalNodes>
          <leafValues>-0.1243666335940361 0.13951930403709412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.0023692245595157146</internalNodes>
          <leafValues>0.13138648867607117 -0.14262935519218445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.0001141373795690015</internalNodes>
          <leafValues>-0.14885635673999786 0.13160134851932526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0026296807918697596</internalNodes>
          <leafValues>0.07970181107521057 -0.25126153230667114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 0.0008314598817378283</internalNodes>
          <leafValues>-0.09985430538654327 0.18828184902668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.0023954003117978573</internalNodes>
          <leafValues>-0.09288112819194794 0.1851431429386139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.015086151659488678</internalNodes>
          <leafValues>-0.31351879239082336 0.0599319189786911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.004750738851726055</internalNodes>
          <leafValues>-0.049915000796318054 0.4018705189228058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.007164744194597006</internalNodes>
          <leafValues>0.19373083114624023 -0.09117161482572556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.015288164839148521</internalNodes>
          <leafValues>0.24474452435970306 -0.07925186306238174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 -0.06666849553585052</internalNodes>
          <leafValues>-0.4321659803390503 0.04248644411563873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.05435054004192352</internalNodes>
          <leafValues>-0.683445394039154 0.02311960607767105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.0023148609325289726</internalNodes>
          <leafValues>0.12986107170581818 -0.13748131692409515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.00550629198551178</internalNodes>
          <leafValues>0.1238328069448471 -0.14161185920238495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.007530979812145233</internalNodes>
          <leafValues>0.1687205284833908 -0.10492788255214691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 0.061239488422870636</internalNodes>
          <leafValues>-0.03491589426994324 0.518486499786377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.005457500461488962</internalNodes>
          <leafValues>0.2182825654745102 -0.0803779661655426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 0.004965624772012234</internalNodes>
          <leafValues>0.028446221724152565 -0.6142247915267944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.1003662496805191</internalNodes>
          <leafValues>0.020660599693655968 -0.6938179731369019</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.3414020538330078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 40 0.025520052760839462</internalNodes>
          <leafValues>-0.14699164032936096 0.3675473928451538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.0002597535203676671</internalNodes>
          <leafValues>-0.24454453587532043 0.1377113163471222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.0012762071564793587</internalNodes>
          <leafValues>0.21259543299674988 -0.14055471122264862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 -0.018375791609287262</internalNodes>
          <leafValues>0.2574130594730377 -0.11033613234758377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.0003777164965867996</internalNodes>
          <leafValues>0.054668672382831573 -0.487917959690094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.003264903323724866</internalNodes>
          <leafValues>0.07272341847419739 -0.3176911473274231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 -0.35695844888687134</internalNodes>
          <leafValues>0.6245227456092834 -0.040350429713726044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 -0.010385042056441307</internalNodes>
          <leafValues>0.2088097631931305 -0.10693541169166565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.0002715883601922542</internalNodes>
          <leafValues>-0.3417547941207886 0.06558988243341446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.010687128640711308</internalNodes>
          <leafValues>0.032268308103084564 -0.5595632791519165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.0017794313607737422</internalNodes>
          <leafValues>0.2035818099975586 -0.0974840521812439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.0037548160180449486</internalNodes>
          <leafValues>-0.06577393412590027 0.28251415491104126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 0.01270319800823927</internalNodes>
          <leafValues>-0.09254881739616394 0.2231156975030899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.006493451539427042</internalNodes>
          <leafValues>-0.54110187292099 0.035356152802705765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 2.6949548555421643e-05</internalNodes>
          <leafValues>-0.1492280513048172 0.13860292732715607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0034617390483617783</internalNodes>
          <leafValues>0.18419790267944336 -0.09871736168861389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.0034802923910319805</internalNodes>
          <leafValues>0.21481136977672577 -0.0872894898056984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.03868500888347626</internalNodes>
          <leafValues>0.037255242466926575 -0.5626869797706604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.0012968671508133411</internalNodes>
          <leafValues>0.3641148507595062 -0.05507641285657883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.018354259431362152</internalNodes>
          <leafValues>0.22305412590503693 -0.0860014408826828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0011622235178947449</internalNodes>
          <leafValues>-0.4670954644680023 0.03886415436863899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.0016830202657729387</internalNodes>
          <leafValues>0.22828258574008942 -0.08183971047401428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.003376421984285116</internalNodes>
          <leafValues>-0.06873737275600433 0.2534756064414978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.03993234038352966</internalNodes>
          <leafValues>0.34260523319244385 -0.05235736817121506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.008933335542678833</internalNodes>
          <leafValues>0.19054503738880157 -0.09216001629829407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.041989464312791824</internalNodes>
          <leafValues>0.02899254858493805 -0.6586170792579651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.00017363860388286412</internalNodes>
          <leafValues>0.17651842534542084 -0.10843340307474136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.005246644839644432</internalNodes>
          <leafValues>0.1740826964378357 -0.10594005882740021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.009131813421845436</internalNodes>
          <leafValues>0.15251892805099487 -0.11733715981245041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.00962570309638977</internalNodes>
          <leafValues>0.20883753895759583 -0.0955362543463707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.0192542914301157</internalNodes>
          <leafValues>0.3128500282764435 -0.0708717554807663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.15306876599788666</internalNodes>
          <leafValues>0.07491546869277954 -0.2547891139984131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.024337131530046463</internalNodes>
          <leafValues>-0.029594773426651955 0.692592203617096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.004497450776398182</internalNodes>
          <leafValues>0.1876673400402069 -0.09529120475053787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.014239761978387833</internalNodes>
          <leafValues>0.1670694798231125 -0.11321833729743958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.0036856248043477535</internalNodes>
          <leafValues>0.16691741347312927 -0.10527310520410538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.014448566362261772</internalNodes>
          <leafValues>-0.6007305979728699 0.02915644273161888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 0.0008189387153834105</internalNodes>
          <leafValues>0.06397558003664017 -0.27072179317474365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.0010858713649213314</internalNodes>
          <leafValues>0.11579563468694687 -0.1475599855184555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 -0.0004132143221795559</internalNodes>
          <leafValues>0.13042433559894562 -0.12554265558719635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.008211859501898289</internalNodes>
          <leafValues>-0.08758707344532013 0.2479773759841919</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.0229253638535738</internalNodes>
          <leafValues>-0.07737749814987183 0.21941004693508148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.004053003154695034</internalNodes>
          <leafValues>0.0412985123693943 -0.45737701654434204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 0.013272585347294807</internalNodes>
          <leafValues>-0.07874581962823868 0.25502002239227295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.06495922803878784</internalNodes>
          <leafValues>-0.3590949773788452 0.045727651566267014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.03068949282169342</internalNodes>
          <leafValues>0.37230581045150757 -0.05072176083922386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.003239974845200777</internalNodes>
          <leafValues>-0.31676244735717773 0.05394480377435684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.21119621396064758</internalNodes>
          <leafValues>0.4635615348815918 -0.038255367428064346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.09714223444461823</internalNodes>
          <leafValues>-0.4535388946533203 0.042096588760614395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.02007059007883072</internalNodes>
          <leafValues>0.37192949652671814 -0.047210995107889175</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2541357278823853</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 31 -0.009531581774353981</internalNodes>
          <leafValues>0.27466291189193726 -0.16480036079883575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.021767716854810715</internalNodes>
          <leafValues>0.08415539562702179 -0.4102347791194916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.022754507139325142</internalNodes>
          <leafValues>-0.10927058011293411 0.2832317352294922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.0010941913351416588</internalNodes>
          <leafValues>-0.20009559392929077 0.14447908103466034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.012706432491540909</internalNodes>
          <leafValues>-0.12063462287187576 0.21628767251968384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.05116017907857895</internalNodes>
          <leafValues>-0.060421403497457504 0.47862496972084045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.028207367286086082</internalNodes>
          <leafValues>0.3807007670402527 -0.059952910989522934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.04193262755870819</internalNodes>
          <leafValues>0.5451000928878784 -0.04252165928483009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.0013875990407541394</internalNodes>
          <leafValues>0.0405392050743103 -0.5979906320571899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.012281673029065132</internalNodes>
          <leafValues>0.20951524376869202 -0.10158003121614456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.011021827347576618</internalNodes>
          <leafValues>0.16031840443611145 -0.14594224095344543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.0230986587703228</internalNodes>
          <leafValues>-0.1039508506655693 0.19647490978240967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.0013022455386817455</internalNodes>
          <leafValues>-0.057104337960481644 0.33486640453338623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00013992140884511173</internalNodes>
          <leafValues>0.06477192789316177 -0.32365474104881287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.0025008684024214745</internalNodes>
          <leafValues>0.16319432854652405 -0.12508292496204376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.0030043981969356537</internalNodes>
          <leafValues>0.10846982896327972 -0.1852090209722519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 -0.00980796106159687</internalNodes>
          <leafValues>0.26498204469680786 -0.09569552540779114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.10088664293289185</internalNodes>
          <leafValues>-0.6841444373130798 0.028021493926644325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.00041142047848552465</internalNodes>
          <leafValues>0.033836960792541504 -0.49107804894447327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 -0.0024616182781755924</internalNodes>
          <leafValues>0.2269667685031891 -0.08311745524406433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.001208487432450056</internalNodes>
          <leafValues>0.1961240917444229 -0.10883821547031403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.029908983036875725</internalNodes>
          <leafValues>-0.3685230314731598 0.04892395809292793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 -0.04541768133640289</internalNodes>
          <leafValues>0.2896233797073364 -0.06360981613397598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.065312460064888</internalNodes>
          <leafValues>-0.05254729464650154 0.3507082164287567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.008889362215995789</internalNodes>
          <leafValues>0.20520997047424316 -0.08304605633020401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.02878992259502411</internalNodes>
          <leafValues>-0.03495113179087639 0.48354658484458923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 -0.10615047812461853</internalNodes>
          <leafValues>-0.5615394115447998 0.03427639231085777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.004418549127876759</internalNodes>
          <leafValues>-0.502324104309082 0.030226532369852066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.031504396349191666</internalNodes>
          <leafValues>0.02328595146536827 -0.6593915224075317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 -0.3661941587924957</internalNodes>
          <leafValues>0.6356495022773743 -0.03122526966035366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.02539961412549019</internalNodes>
          <leafValues>0.24345828592777252 -0.0695769190788269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 -0.013855678960680962</internalNodes>
          <leafValues>0.1823207288980484 -0.11054453253746033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.09808261692523956</internalNodes>
          <leafValues>-0.061003394424915314 0.2853435277938843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.002833652775734663</internalNodes>
          <leafValues>-0.07255563139915466 0.2522315979003906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.007938604801893234</internalNodes>
          <leafValues>0.1867777407169342 -0.09448442608118057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.00308897253125906</internalNodes>
          <leafValues>0.2501332461833954 -0.06848452240228653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.03007236309349537</internalNodes>
          <leafValues>0.20466646552085876 -0.09117747843265533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.10259495675563812</internalNodes>
          <leafValues>-0.920671284198761 0.0226733535528183</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.2389197051525116</internalNodes>
          <leafValues>0.30694228410720825 -0.06323699653148651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.0012656222097575665</internalNodes>
          <leafValues>-0.493866890668869 0.03721257299184799</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.0028184005059301853</internalNodes>
          <leafValues>0.2734359800815582 -0.06713103502988815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.000865033594891429</internalNodes>
          <leafValues>0.15785935521125793 -0.10269098728895187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.01647644117474556</internalNodes>
          <leafValues>-0.6489627957344055 0.02578051947057247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.022801851853728294</internalNodes>
          <leafValues>-0.4943314492702484 0.030205335468053818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.015716522932052612</internalNodes>
          <leafValues>-0.03873421996831894 0.47550782561302185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.001332223298959434</internalNodes>
          <leafValues>0.16314926743507385 -0.10959777235984802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.004577323794364929</internalNodes>
          <leafValues>0.1503942459821701 -0.11198962479829788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.04117400199174881</internalNodes>
          <leafValues>-0.6831888556480408 0.024773087352514267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.124445840716362</internalNodes>
          <leafValues>-0.9225035309791565 0.01462078932672739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.0022013834677636623</internalNodes>
          <leafValues>-0.07781584560871124 0.2354811728000641</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2683453559875488</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 191 -0.0021522031165659428</internalNodes>
          <leafValues>0.17019858956336975 -0.20830270648002625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.001917485031299293</internalNodes>
          <leafValues>-0.17796291410923004 0.17790351808071136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.00023785405210219324</internalNodes>
          <leafValues>-0.23610667884349823 0.12267749756574631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.002300602849572897</internalNodes>
          <leafValues>-0.34868472814559937 0.07066760957241058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.050851043313741684</internalNodes>
          <leafValues>-0.4794517457485199 0.05175631493330002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.026499230414628983</internalNodes>
          <leafValues>-0.06184133514761925 0.3950459957122803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0004379228048492223</internalNodes>
          <leafValues>-0.40116915106773376 0.05869131535291672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.0005772457225248218</internalNodes>
          <leafValues>0.2091006189584732 -0.10731436312198639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.006093320436775684</internalNodes>
          <leafValues>-0.07890190929174423 0.26468268036842346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.000722430762834847</internalNodes>
          <leafValues>-0.6381909251213074 0.0331481508910656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.00014102828572504222</internalNodes>
          <leafValues>0.08064275234937668 -0.24558348953723907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 -0.013440363109111786</internalNodes>
          <leafValues>0.2813814878463745 -0.07181168347597122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 0.06314392387866974</internalNodes>
          <leafValues>-0.04447833448648453 0.45141446590423584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.00295590003952384</internalNodes>
          <leafValues>-0.44869402050971985 0.04633443057537079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.04042948782444</internalNodes>
          <leafValues>0.37326958775520325 -0.05182512849569321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.17748507857322693</internalNodes>
          <leafValues>-0.6620726585388184 0.02880755066871643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.004911977797746658</internalNodes>
          <leafValues>0.15701960027217865 -0.123801589012146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.019877906888723373</internalNodes>
          <leafValues>0.18961462378501892 -0.12766717374324799</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.0059009725227952</internalNodes>
          <leafValues>0.04410937428474426 -0.48604148626327515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 0.16635170578956604</internalNodes>
          <leafValues>-0.04560495540499687 0.5356811285018921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.0008245481876656413</internalNodes>
          <leafValues>0.10453484952449799 -0.1929207146167755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.01976839266717434</internalNodes>
          <leafValues>0.3843653202056885 -0.0502006895840168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.02001720666885376</internalNodes>
          <leafValues>0.17847873270511627 -0.12310291081666946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.0015604756772518158</internalNodes>
          <leafValues>-0.11304257065057755 0.2012328803539276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0005716887535527349</internalNodes>
          <leafValues>-0.33243268728256226 0.060077447444200516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0039147608913481236</internalNodes>
          <leafValues>0.12311781942844391 -0.1633421927690506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.0021727492567151785</internalNodes>
          <leafValues>0.23544622957706451 -0.08208853006362915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 0.004895217716693878</internalNodes>
          <leafValues>0.047783102840185165 -0.3815431296825409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.018433725461363792</internalNodes>
          <leafValues>0.022373545914888382 -0.7200800180435181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.00022747795446775854</internalNodes>
          <leafValues>0.054028451442718506 -0.30146321654319763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.0023082466796040535</internalNodes>
          <leafValues>0.18096522986888885 -0.09372429549694061</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.029841765761375427</internalNodes>
          <leafValues>-0.7322438955307007 0.025886934250593185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.0009580777841620147</internalNodes>
          <leafValues>0.1819714903831482 -0.09363606572151184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.05455730855464935</internalNodes>
          <leafValues>-0.5905392169952393 0.02826516516506672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.020702116191387177</internalNodes>
          <leafValues>0.2599985599517822 -0.07786828279495239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.006671326234936714</internalNodes>
          <leafValues>-0.058669134974479675 0.32157275080680847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.034484535455703735</internalNodes>
          <leafValues>-0.43521422147750854 0.040046077221632004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 0.007250011898577213</internalNodes>
          <leafValues>0.03815585374832153 -0.4378974437713623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 -0.010971501469612122</internalNodes>
          <leafValues>0.22204144299030304 -0.08526448160409927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 -0.01806231215596199</internalNodes>
          <leafValues>-0.32812193036079407 0.05749411880970001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.007578249555081129</internalNodes>
          <leafValues>0.16946683824062347 -0.10476458817720413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.11249157786369324</internalNodes>
          <leafValues>-0.5862286686897278 0.030535690486431122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.0011377562768757343</internalNodes>
          <leafValues>0.18982717394828796 -0.0927041694521904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.003200686536729336</internalNodes>
          <leafValues>-0.07351423054933548 0.2315901517868042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0002511449274607003</internalNodes>
          <leafValues>-0.37915024161338806 0.047541163861751556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.1407756805419922</internalNodes>
          <leafValues>-0.61102694272995 0.02810284122824669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.015555715188384056</internalNodes>
          <leafValues>0.25026735663414 -0.07090883702039719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 0.043470121920108795</internalNodes>
          <leafValues>-0.058665793389081955 0.27073174715042114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.004198637790977955</internalNodes>
          <leafValues>0.2252812385559082 -0.07158283144235611</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.007579283323138952</internalNodes>
          <leafValues>-0.7858069539070129 0.022509466856718063</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.223028302192688</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 -0.01128088217228651</internalNodes>
          <leafValues>0.2921430170536041 -0.14335229992866516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.009206140413880348</internalNodes>
          <leafValues>0.09241800755262375 -0.32662177085876465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.010347791016101837</internalNodes>
          <leafValues>-0.062039487063884735 0.4230950176715851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.007430044002830982</internalNodes>
          <leafValues>0.18686601519584656 -0.13124670088291168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.015002816915512085</internalNodes>
          <leafValues>-0.11315427720546722 0.23142360150814056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0006004952592775226</internalNodes>
          <leafValues>-0.10306008905172348 0.22260364890098572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.08181343972682953</internalNodes>
          <leafValues>0.05858135223388672 -0.3968034088611603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.023651987314224243</internalNodes>
          <leafValues>-0.03521587327122688 0.7880872488021851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.001949934521690011</internalNodes>
          <leafValues>-0.38285690546035767 0.07157943397760391</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.013601996004581451</internalNodes>
          <leafValues>0.41748127341270447 -0.05971815809607506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.0008592922240495682</internalNodes>
          <leafValues>-0.40890252590179443 0.05672694742679596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.004798484034836292</internalNodes>
          <leafValues>0.21483799815177917 -0.09581011533737183</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 -0.002971308073028922</internalNodes>
          <leafValues>0.2320621907711029 -0.09108125418424606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.003657139139249921</internalNodes>
          <leafValues>-0.07840222120285034 0.2582547962665558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -6.102120823925361e-05</internalNodes>
          <leafValues>0.15654824674129486 -0.1393621861934662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.0011716762091964483</internalNodes>
          <leafValues>0.1929294764995575 -0.10065352916717529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 0.05832787975668907</internalNodes>
          <leafValues>-0.037538766860961914 0.5167826414108276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0022263701539486647</internalNodes>
          <leafValues>0.08359342068433762 -0.2360232025384903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.03770507127046585</internalNodes>
          <leafValues>0.2146836668252945 -0.09001778066158295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.0064111812971532345</internalNodes>
          <leafValues>0.17504286766052246 -0.13133789598941803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.010130086913704872</internalNodes>
          <leafValues>0.21532973647117615 -0.09022987633943558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.006216747686266899</internalNodes>
          <leafValues>0.20221559703350067 -0.11959056556224823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.00263333972543478</internalNodes>
          <leafValues>0.12485483288764954 -0.15807005763053894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.002962005091831088</internalNodes>
          <leafValues>0.16765284538269043 -0.12191194295883179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.008708048611879349</internalNodes>
          <leafValues>0.03904874995350838 -0.5239981412887573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.030306078493595123</internalNodes>
          <leafValues>-0.5301486849784851 0.03417833149433136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.0033438103273510933</internalNodes>
          <leafValues>0.2668846547603607 -0.07831744104623795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0004431552952155471</internalNodes>
          <leafValues>0.06858330965042114 -0.29513320326805115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 0.0197472982108593</internalNodes>
          <leafValues>-0.05266508460044861 0.3763708472251892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0005775518948212266</internalNodes>
          <leafValues>0.03629332780838013 -0.6072300672531128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.001475083758123219</internalNodes>
          <leafValues>-0.5427037477493286 0.033071208745241165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.058997996151447296</internalNodes>
          <leafValues>-0.831432044506073 0.016785282641649246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.0018371636979281902</internalNodes>
          <leafValues>0.1784769594669342 -0.11052796989679337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.019231755286455154</internalNodes>
          <leafValues>-0.24890770018100739 0.0728330984711647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.0514017716050148</internalNodes>
          <leafValues>-0.04748260974884033 0.39268386363983154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.009907865896821022</internalNodes>
          <leafValues>-0.12337258458137512 0.14897340536117554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.00012926154886372387</internalNodes>
          <leafValues>0.11228988319635391 -0.19045601785182953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.0034820784348994493</internalNodes>
          <leafValues>-0.08004295080900192 0.23824818432331085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.0048340363427996635</internalNodes>
          <leafValues>0.06193818897008896 -0.30154693126678467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.000727955368347466</internalNodes>
          <leafValues>-0.18183402717113495 0.10500188171863556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.007766345981508493</internalNodes>
          <leafValues>-0.0930611714720726 0.18979063630104065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.0016639216337352991</internalNodes>
          <leafValues>0.2211550623178482 -0.08465319126844406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -9.104945638682693e-05</internalNodes>
          <leafValues>0.09700378030538559 -0.18407268822193146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.07458361983299255</internalNodes>
          <leafValues>-0.6014365553855896 0.029955092817544937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.0031135999597609043</internalNodes>
          <leafValues>0.28147342801094055 -0.06891185790300369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 0.008007020689547062</internalNodes>
          <leafValues>-0.07973451167345047 0.22189372777938843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.00257942546159029</internalNodes>
          <leafValues>0.032977934926748276 -0.5719487071037292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0017369401175528765</internalNodes>
          <leafValues>-0.08921317756175995 0.2045632004737854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.02864551544189453</internalNodes>
          <leafValues>0.28972095251083374 -0.06007054075598717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.04027961939573288</internalNodes>
          <leafValues>0.3990825414657593 -0.04724360257387161</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2561627626419067</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 202 -0.0056328377686440945</internalNodes>
          <leafValues>0.18069587647914886 -0.19270449876785278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.002753020729869604</internalNodes>
          <leafValues>-0.14782564342021942 0.18665219843387604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 0.014033248648047447</internalNodes>
          <leafValues>0.031063439324498177 -0.8415707945823669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.0026560164988040924</internalNodes>
          <leafValues>-0.062336619943380356 0.44654837250709534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -9.735726052895188e-05</internalNodes>
          <leafValues>0.0784466490149498 -0.3407628834247589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.0007466014940291643</internalNodes>
          <leafValues>0.17398013174533844 -0.14048974215984344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.06301875412464142</internalNodes>
          <leafValues>-0.055665984749794006 0.4839671552181244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0014876360073685646</internalNodes>
          <leafValues>-0.43823421001434326 0.05125157907605171</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.0010293895611539483</internalNodes>
          <leafValues>0.16913345456123352 -0.12483261525630951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 -0.006137385498732328</internalNodes>
          <leafValues>0.2884391248226166 -0.07519844174385071</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.012102516368031502</internalNodes>
          <leafValues>0.24906453490257263 -0.08915886282920837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.03226427361369133</internalNodes>
          <leafValues>-0.4859255254268646 0.04388560727238655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 -0.0005439883098006248</internalNodes>
          <leafValues>0.190346822142601 -0.11548355221748352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.0005340244388207793</internalNodes>
          <leafValues>0.03856348991394043 -0.5651569962501526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.02568071149289608</internalNodes>
          <leafValues>-0.057445790618658066 0.38745740056037903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 0.04745640605688095</internalNodes>
          <leafValues>-0.04816018044948578 0.40026336908340454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.008484268561005592</internalNodes>
          <leafValues>0.17746469378471375 -0.11711759120225906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 0.010866864584386349</internalNodes>
          <leafValues>-0.0755908265709877 0.2946876287460327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.0752088874578476</internalNodes>
          <leafValues>0.0326884426176548 -0.7532859444618225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.002745232544839382</internalNodes>
          <leafValues>-0.4018658995628357 0.04937013238668442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0002874370838981122</internalNodes>
          <leafValues>0.1725264936685562 -0.12274236977100372</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.03574312478303909</internalNodes>
          <leafValues>0.4340238869190216 -0.043602414429187775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.003897707909345627</internalNodes>
          <leafValues>0.04899333044886589 -0.4199276268482208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.002802058821544051</internalNodes>
          <leafValues>0.18710756301879883 -0.1051192358136177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.004124983213841915</internalNodes>
          <leafValues>0.1566530168056488 -0.12232519686222076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.006340919062495232</internalNodes>
          <leafValues>0.038913849741220474 -0.5129156708717346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 0.0055160000920295715</internalNodes>
          <leafValues>-0.10721955448389053 0.19868162274360657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.005002589896321297</internalNodes>
          <leafValues>-0.45372211933135986 0.04761387035250664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 0.036823634058237076</internalNodes>
          <leafValues>-0.07532179355621338 0.28017377853393555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.0029072798788547516</internalNodes>
          <leafValues>0.18559801578521729 -0.1046551987528801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.00786876492202282</internalNodes>
          <leafValues>-0.4398394525051117 0.04487939551472664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0003960555186495185</internalNodes>
          <leafValues>0.13250906765460968 -0.163889542222023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.023459065705537796</internalNodes>
          <leafValues>0.02982301078736782 -0.658950686454773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.0022855279967188835</internalNodes>
          <leafValues>-0.06748069077730179 0.3059752583503723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.042094677686691284</internalNodes>
          <leafValues>-0.028617436066269875 0.6275410056114197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.02236245572566986</internalNodes>
          <leafValues>-0.06883785873651505 0.2690652310848236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0179384034126997</internalNodes>
          <leafValues>-0.07881100475788116 0.240005224943161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.18376806378364563</internalNodes>
          <leafValues>0.032743602991104126 -0.600360631942749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.001987250056117773</internalNodes>
          <leafValues>0.2287268489599228 -0.08566094189882278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.014345673844218254</internalNodes>
          <leafValues>0.027916843071579933 -0.7046525478363037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.0033063930459320545</internalNodes>
          <leafValues>0.14597272872924805 -0.13240820169448853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.0027986103668808937</internalNodes>
          <leafValues>-0.4158655107021332 0.05151920020580292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.01375587284564972</internalNodes>
          <leafValues>0.3035798966884613 -0.0676531046628952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 -0.046988584101200104</internalNodes>
          <leafValues>-0.6415261030197144 0.030031586065888405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.007114524953067303</internalNodes>
          <leafValues>0.2182909995317459 -0.08847489207983017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.014582309871912003</internalNodes>
          <leafValues>0.28320521116256714 -0.07053301483392715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.004291130229830742</internalNodes>
          <leafValues>-0.08409469574689865 0.22873754799365997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.023985620588064194</internalNodes>
          <leafValues>0.03155670687556267 -0.6383640170097351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.0022282670252025127</internalNodes>
          <leafValues>-0.10274109244346619 0.1890864372253418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.0033249850384891033</internalNodes>
          <leafValues>0.11639834195375443 -0.1581926792860031</leafValues>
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
        <_>18 2 2 2 -1.0</_>
        <_>19 2 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 2 3 -1.0</_>
        <_>8 1 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 2 3 -1.0</_>
        <_>7 14 1 3 2.0</_>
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
        <_>9 0 2 4 -1.0</_>
        <_>10 0 1 4 2.0</_>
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
        <_>9 2 2 6 -1.0</_>
        <_>10 2 1 6 2.0</_>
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
        <_>17 0 2 11 -1.0</_>
        <_>18 0 1 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 2 11 -1.0</_>
        <_>4 9 1 11 2.0</_>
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
        <_>8 8 2 12 -1.0</_>
        <_>9 8 1 12 2.0</_>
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
        <_>14 1 4 1 -1.0</_>
        <_>16 1 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 4 1 -1.0</_>
        <_>17 7 2 1 2.0</_>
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
        <_>2 5 4 2 -1.0</_>
        <_>4 5 2 2 2.0</_>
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
        <_>1 1 4 4 -1.0</_>
        <_>3 1 2 4 2.0</_>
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
        <_>15 15 4 4 -1.0</_>
        <_>17 15 2 4 2.0</_>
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
        <_>10 4 4 9 -1.0</_>
        <_>12 4 2 9 2.0</_>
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
        <_>2 1 4 10 -1.0</_>
        <_>4 1 2 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 4 11 -1.0</_>
        <_>3 9 2 11 2.0</_>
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
        <_>6 2 4 18 -1.0</_>
        <_>8 2 2 18 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 6 1 -1.0</_>
        <_>6 2 3 1 2.0</_>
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
        <_>1 4 6 4 -1.0</_>
        <_>4 4 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 6 6 -1.0</_>
        <_>7 1 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 6 6 -1.0</_>
        <_>13 11 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 6 9 -1.0</_>
        <_>14 6 3 9 2.0</_>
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
        <_>12 0 6 19 -1.0</_>
        <_>15 0 3 19 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 8 1 -1.0</_>
        <_>14 1 4 1 2.0</_>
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
        <_>6 0 8 2 -1.0</_>
        <_>10 0 4 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 8 2 -1.0</_>
        <_>5 1 4 2 2.0</_>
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
        <_>1 12 8 7 -1.0</_>
        <_>5 12 4 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 8 8 -1.0</_>
        <_>8 2 4 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 8 9 -1.0</_>
        <_>8 11 4 9 2.0</_>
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
        <_>11 6 8 13 -1.0</_>
        <_>15 6 4 13 2.0</_>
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
        <_>0 0 12 3 -1.0</_>
        <_>6 0 6 3 2.0</_>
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
        <_>0 3 12 16 -1.0</_>
        <_>6 3 6 16 2.0</_>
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
        <_>2 1 14 8 -1.0</_>
        <_>9 1 7 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 16 15 -1.0</_>
        <_>10 3 8 15 2.0</_>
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
        <_>0 1 18 18 -1.0</_>
        <_>9 1 9 18 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 1 2 -1.0</_>
        <_>10 15 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 1 4 -1.0</_>
        <_>5 13 1 2 2.0</_>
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
        <_>3 16 2 4 -1.0</_>
        <_>3 18 2 2 2.0</_>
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
        <_>13 3 3 2 -1.0</_>
        <_>13 4 3 1 2.0</_>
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
        <_>2 4 3 14 -1.0</_>
        <_>2 11 3 7 2.0</_>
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
        <_>4 0 5 2 -1.0</_>
        <_>4 1 5 1 2.0</_>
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
        <_>1 14 5 6 -1.0</_>
        <_>1 17 5 3 2.0</_>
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
        <_>2 3 7 4 -1.0</_>
        <_>2 5 7 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 7 4 -1.0</_>
        <_>8 7 7 2 2.0</_>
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
        <_>5 16 7 4 -1.0</_>
        <_>5 18 7 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 7 8 -1.0</_>
        <_>2 11 7 4 2.0</_>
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
        <_>3 15 8 2 -1.0</_>
        <_>3 16 8 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 8 2 -1.0</_>
        <_>6 17 8 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 8 4 -1.0</_>
        <_>12 2 8 2 2.0</_>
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
        <_>4 0 10 20 -1.0</_>
        <_>4 10 10 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 11 2 -1.0</_>
        <_>7 4 11 1 2.0</_>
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
        <_>3 0 11 4 -1.0</_>
        <_>3 2 11 2 2.0</_>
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
        <_>2 0 12 18 -1.0</_>
        <_>2 9 12 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 13 8 -1.0</_>
        <_>4 12 13 4 2.0</_>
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
        <_>3 1 15 16 -1.0</_>
        <_>3 9 15 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 16 2 -1.0</_>
        <_>3 8 16 1 2.0</_>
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
        <_>0 9 16 10 -1.0</_>
        <_>0 14 16 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 16 14 -1.0</_>
        <_>2 11 16 7 2.0</_>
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
        <_>1 16 17 4 -1.0</_>
        <_>1 18 17 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 17 10 -1.0</_>
        <_>1 10 17 5 2.0</_>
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
        <_>0 2 3 1 -1.0</_>
        <_>1 2 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 3 1 -1.0</_>
        <_>5 2 1 1 3.0</_>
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
        <_>14 0 3 2 -1.0</_>
        <_>15 0 1 2 3.0</_>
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
        <_>10 9 3 3 -1.0</_>
        <_>11 9 1 3 3.0</_>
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
        <_>7 15 3 3 -1.0</_>
        <_>8 15 1 3 3.0</_>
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
        <_>16 5 3 6 -1.0</_>
        <_>17 5 1 6 3.0</_>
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
        <_>7 10 3 8 -1.0</_>
        <_>8 10 1 8 3.0</_>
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
        <_>17 6 3 9 -1.0</_>
        <_>18 6 1 9 3.0</_>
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
        <_>1 4 3 10 -1.0</_>
        <_>2 4 1 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 10 -1.0</_>
        <_>9 8 1 10 3.0</_>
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
        <_>12 6 3 12 -1.0</_>
        <_>13 6 1 12 3.0</_>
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
        <_>11 3 3 14 -1.0</_>
        <_>12 3 1 14 3.0</_>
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
        <_>1 3 3 15 -1.0</_>
        <_>2 3 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 17 -1.0</_>
        <_>12 2 1 17 3.0</_>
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
        <_>2 6 6 3 -1.0</_>
        <_>4 6 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 6 3 -1.0</_>
        <_>6 12 2 3 3.0</_>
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
        <_>3 3 6 4 -1.0</_>
        <_>5 3 2 4 3.0</_>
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
        <_>6 3 6 5 -1.0</_>
        <_>8 3 2 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 5 -1.0</_>
        <_>11 8 2 5 3.0</_>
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
        <_>11 12 6 6 -1.0</_>
        <_>13 12 2 6 3.0</_>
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
        <_>0 9 6 7 -1.0</_>
        <_>2 9 2 7 3.0</_>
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
        <_>7 2 6 15 -1.0</_>
        <_>9 2 2 15 3.0</_>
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
        <_>5 12 9 1 -1.0</_>
        <_>8 12 3 1 3.0</_>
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
        <_>6 15 9 1 -1.0</_>
        <_>9 15 3 1 3.0</_>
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
        <_>10 3 9 4 -1.0</_>
        <_>13 3 3 4 3.0</_>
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
        <_>0 14 9 6 -1.0</_>
        <_>3 14 3 6 3.0</_>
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
        <_>6 5 9 13 -1.0</_>
        <_>9 5 3 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 9 16 -1.0</_>
        <_>11 0 3 16 3.0</_>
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
        <_>2 5 12 1 -1.0</_>
        <_>6 5 4 1 3.0</_>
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
        <_>0 10 12 2 -1.0</_>
        <_>4 10 4 2 3.0</_>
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
        <_>8 5 12 6 -1.0</_>
        <_>12 5 4 6 3.0</_>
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
        <_>3 10 15 2 -1.0</_>
        <_>8 10 5 2 3.0</_>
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
        <_>18 4 1 3 -1.0</_>
        <_>18 5 1 1 3.0</_>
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
        <_>19 13 1 3 -1.0</_>
        <_>19 14 1 1 3.0</_>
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
        <_>3 14 2 3 -1.0</_>
        <_>3 15 2 1 3.0</_>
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
        <_>1 3 2 9 -1.0</_>
        <_>1 6 2 3 3.0</_>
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
        <_>15 2 3 3 -1.0</_>
        <_>15 3 3 1 3.0</_>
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
        <_>8 3 4 3 -1.0</_>
        <_>8 4 4 1 3.0</_>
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
        <_>0 11 4 6 -1.0</_>
        <_>0 13 4 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 4 9 -1.0</_>
        <_>3 9 4 3 3.0</_>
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
        <_>2 11 5 9 -1.0</_>
        <_>2 14 5 3 3.0</_>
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
        <_>8 0 7 3 -1.0</_>
        <_>8 1 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 7 3 -1.0</_>
        <_>0 2 7 1 3.0</_>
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
        <_>7 17 7 3 -1.0</_>
        <_>7 18 7 1 3.0</_>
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
        <_>9 9 9 6 -1.0</_>
        <_>9 11 9 2 3.0</_>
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
        <_>5 17 10 3 -1.0</_>
        <_>5 18 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 10 6 -1.0</_>
        <_>3 13 10 2 3.0</_>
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
        <_>5 10 12 3 -1.0</_>
        <_>5 11 12 1 3.0</_>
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
        <_>0 4 13 3 -1.0</_>
        <_>0 5 13 1 3.0</_>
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
        <_>5 5 15 9 -1.0</_>
        <_>5 8 15 3 3.0</_>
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
        <_>3 2 16 6 -1.0</_>
        <_>3 4 16 2 3.0</_>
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
        <_>11 0 2 2 -1.0</_>
        <_>12 0 1 1 2.0</_>
        <_>11 1 1 1 2.0</_>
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
        <_>11 3 2 2 -1.0</_>
        <_>12 3 1 1 2.0</_>
        <_>11 4 1 1 2.0</_>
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
        <_>18 11 2 2 -1.0</_>
        <_>19 11 1 1 2.0</_>
        <_>18 12 1 1 2.0</_>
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
        <_>3 14 2 4 -1.0</_>
        <_>4 14 1 2 2.0</_>
        <_>3 16 1 2 2.0</_>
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
        <_>10 11 2 8 -1.0</_>
        <_>11 11 1 4 2.0</_>
        <_>10 15 1 4 2.0</_>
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
        <_>2 2 2 10 -1.0</_>
        <_>3 2 1 5 2.0</_>
        <_>2 7 1 5 2.0</_>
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
        <_>17 0 2 12 -1.0</_>
        <_>18 0 1 6 2.0</_>
        <_>17 6 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 2 16 -1.0</_>
        <_>9 1 1 8 2.0</_>
        <_>8 9 1 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 2 16 -1.0</_>
        <_>11 4 1 8 2.0</_>
        <_>10 12 1 8 2.0</_>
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
        <_>1 5 4 2 -1.0</_>
        <_>3 5 2 1 2.0</_>
        <_>1 6 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 4 2 -1.0</_>
        <_>15 5 2 1 2.0</_>
        <_>13 6 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 4 2 -1.0</_>
        <_>8 7 2 1 2.0</_>
        <_>6 8 2 1 2.0</_>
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
        <_>2 1 4 6 -1.0</_>
        <_>4 1 2 3 2.0</_>
        <_>2 4 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 4 6 -1.0</_>
        <_>3 11 2 3 2.0</_>
        <_>1 14 2 3 2.0</_>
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
        <_>15 6 4 12 -1.0</_>
        <_>17 6 2 6 2.0</_>
        <_>15 12 2 6 2.0</_>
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
        <_>5 4 6 2 -1.0</_>
        <_>8 4 3 1 2.0</_>
        <_>5 5 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 2 -1.0</_>
        <_>9 5 3 1 2.0</_>
        <_>6 6 3 1 2.0</_>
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
        <_>14 1 6 4 -1.0</_>
        <_>17 1 3 2 2.0</_>
        <_>14 3 3 2 2.0</_>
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
        <_>13 10 6 10 -1.0</_>
        <_>16 10 3 5 2.0</_>
        <_>13 15 3 5 2.0</_>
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
        <_>14 5 6 14 -1.0</_>
        <_>17 5 3 7 2.0</_>
        <_>14 12 3 7 2.0</_>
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
        <_>0 7 8 10 -1.0</_>
        <_>4 7 4 5 2.0</_>
        <_>0 12 4 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 8 16 -1.0</_>
        <_>4 2 4 8 2.0</_>
        <_>0 10 4 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 8 18 -1.0</_>
        <_>7 0 4 9 2.0</_>
        <_>3 9 4 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 2 -1.0</_>
        <_>15 3 5 1 2.0</_>
        <_>10 4 5 1 2.0</_>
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
        <_>0 0 14 2 -1.0</_>
        <_>7 0 7 1 2.0</_>
        <_>0 1 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 14 4 -1.0</_>
        <_>10 10 7 2 2.0</_>
        <_>3 12 7 2 2.0</_>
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
        <_>1 6 18 6 -1.0</_>
        <_>10 6 9 3 2.0</_>
        <_>1 9 9 3 2.0</_>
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
        <_>0 10 18 10 -1.0</_>
        <_>9 10 9 5 2.0</_>
        <_>0 15 9 5 2.0</_>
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
        <_>0 11 20 8 -1.0</_>
        <_>10 11 10 4 2.0</_>
        <_>0 15 10 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
